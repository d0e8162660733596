//! `intact` — ship intact-stability assessment.
//!
//! The pipeline, one folder per stage: [`geometry`] (mesh, STL, offsets, validation) →
//! [`ship`] (the ship file) → [`hydrostatics`] (exact clipped integrals, equilibrium, GZ, GM and
//! GZ in waves) → [`rules`] (criterion kinds, rule sets, the weather criterion) → [`dynamics`]
//! (waves, roll models, damping, integrators, roll in waves, the 3-DOF heave–roll–pitch model)
//! → [`paramroll`] (the SGISC parametric-roll levels, Mathieu, averaging) → [`assessment`] (one
//! assessment of every condition) → [`report`], [`sweep`] (many cases planned, sharded, run and
//! merged) and [`cli`].
//!
//! Every reader shares `read_limit` (input files read within a size limit) and `snippet`
//! (what an error message may quote of a file); the long computations tell a [`progress`]
//! observer how far they are. The command line (`src/cli`, parsing and printing only)
//! belongs to the `intact` binary, not to the library.
//!
//! # Example
//!
//! Load the box-barge sample, assess its design condition with the built-in IS Code 2008 rule
//! set, and read the typed result. The box (100 × 20 m, 5 m draft, KG 6 m) has the closed-form
//! GM = T/2 + B²/(12 T) − KG = 3.1667 m, which the GM criterion (Part A 2.2.4) reads.
//!
//! ```
//! use intact::assessment::assess_ship;
//! use intact::rules::builtin::default_rule_set;
//! use intact::ship::load_ship;
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let ship = load_ship(&root.join("ships/box-barge/ship.toml"))?;
//! let rules = default_rule_set()?;
//! let assessment = assess_ship(&ship, &rules, &["design".to_string()])?;
//!
//! let design = &assessment.conditions[0];
//! let (t_m, b_m, kg_m) = (5.0, 20.0, 6.0);
//! let gm_m = t_m / 2.0 + b_m * b_m / (12.0 * t_m) - kg_m;
//! assert!((design.gz.gm_m - gm_m).abs() < 1e-6);
//!
//! let gm_criterion = design.criteria.iter().find(|c| c.id == "IS2008-A2.2.4").unwrap();
//! assert!((gm_criterion.value.unwrap() - gm_m).abs() < 1e-6);
//! assert!(gm_criterion.pass);
//! for c in &design.criteria {
//!     println!("{:<18} {:?} (required {:?}): {:?}", c.id, c.value, c.required, c.verdict);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Conventions (the only place they are written)
//!
//! * **Equation numbers** in brackets, e.g. [6.24] or [7.27], are those of Matusiak, *Dynamics
//!   of a Rigid Ship* (Aalto University, 2013).
//! * **Units**: SI throughout — metres, tonnes (t) for mass and displacement, t/m³ for
//!   density, seconds, newtons inside the dynamics. Angles are **degrees at every interface**
//!   (ship file, command line, JSON, report) and **radians inside** the library; names carry the
//!   unit (`heel_deg`, `heel_rad`). Areas under GZ are in metre·radians.
//! * **Ship (body) frame**: x forward, measured from the aft perpendicular (AP); y to port,
//!   measured from the centreplane; z up, measured from the baseline (keel). Right-handed.
//! * **Earth frame**: X, Y horizontal, Z up, Z = 0 at the still-water surface.
//! * **Heel** φ is a rotation about the ship's x axis; **positive heel puts the starboard side
//!   down** (right-hand rotation about +x, which lifts the port side).
//! * **Trim** θ is a rotation about the y axis; **positive trim is bow down** (right-hand rotation
//!   about +y). Trim is also reported in metres as `draft forward − draft aft` (at the FP and the
//!   AP), so a positive trim in metres is also bow down (by the head).
//! * Body → earth rotation: `R = R_y(θ) · R_x(φ)` (heel first, then trim), and a floating
//!   position places the reference point (x = Lpp/2, y = 0, z = 0) at depth `d` below the surface.
//! * **Drafts** are moulded, measured from the baseline; `draft_m` is at Lpp/2.
//! * **GZ** is `(G − B) · Ŷ_earth` in the heeled position (horizontal transverse distance between
//!   the verticals through G and B); it is positive when it rights the ship from a positive heel.
//!   For a symmetric ship `GZ(−φ) = −GZ(φ)`. KN = GZ + KG·sin φ.
//! * **TCG / TCB** are positive to port; LCG, LCB, LCF are measured from the AP.
//! * Free-surface correction: solid-equivalent method, KG_fluid = KG + ΣFSM/Δ.

pub mod assessment;
pub mod dynamics;
pub mod geometry;
pub mod hydrostatics;
pub(crate) mod numeric;
pub mod paramroll;
pub mod progress;
pub(crate) mod read_limit;
pub mod report;
pub mod rules;
pub mod service;
pub mod ship;
pub(crate) mod snippet;
pub mod sweep;

/// Acceleration of gravity used everywhere, m/s² (IS Code 2.3.2 uses 9.81).
pub const G_M_S2: f64 = 9.81;

/// One knot in m/s (1852 m per hour).
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;
