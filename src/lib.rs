//! `intact` — ship intact-stability assessment.
//!
//! The pipeline, one folder per stage: [`geometry`] (mesh, STL, offsets, validation) →
//! [`hydrostatics`] (exact clipped integrals, equilibrium, GZ) → [`rules`] (criterion kinds,
//! rule sets, the weather criterion) → [`dynamics`] (waves, roll model, damping, integrators,
//! the 3-DOF heave–roll–pitch model) → [`paramroll`] (GM/GZ in waves, SGISC levels, Mathieu,
//! the direct 3-DOF route) → [`report`].
//!
//! Every reader shares [`read_limit`] (input files read within a size limit) and [`snippet`]
//! (what an error message may quote of a file); the long computations tell a [`progress`]
//! observer how far they are. The command line (`src/cli`, parsing and printing only)
//! belongs to the `intact` binary, not to the library.
//!
//! # Conventions (the only place they are written)
//!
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
pub mod numeric;
pub mod paramroll;
pub mod progress;
pub mod read_limit;
pub mod report;
pub mod rules;
pub mod ship;
pub mod snippet;

/// Acceleration of gravity used everywhere, m/s² (IS Code 2.3.2 uses 9.81).
pub const G_M_S2: f64 = 9.81;
