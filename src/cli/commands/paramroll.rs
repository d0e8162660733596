//! `intact paramroll`: parametric-roll screening of one condition (issue 5; sgisc.md §1, §2,
//! §6): Level 1 (both methods), Level 2 (C1, C2), the time-domain onset map, the Ince–Strutt
//! chart with the operating points. Exit 1 when Level 2 finds the condition vulnerable.

use crate::cli::{Outcome, Status};
use crate::paramroll::rules::ParamRollRules;
use crate::paramroll::screen::{screen, TimeDomainSettings};
use crate::ship::load_ship;
use serde_json::Value;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    condition: &str,
    rules: Option<&Path>,
    json: bool,
) -> anyhow::Result<Outcome> {
    let rules = match rules {
        Some(p) => ParamRollRules::load(p)?,
        None => ParamRollRules::builtin()?,
    };
    let ship = load_ship(ship_path)?;
    let s = screen(&ship, condition, &rules, &TimeDomainSettings::default())?;
    let mut warnings = ship.warnings.clone();
    warnings.extend(s.warnings.iter().cloned());
    let vulnerable = s.level2.get("vulnerable") == Some(&Value::Bool(true));
    let stdout = if json {
        serde_json::to_string_pretty(&s)?
    } else {
        let num = |v: &Value, k: &str| {
            v.get(k)
                .and_then(Value::as_f64)
                .map_or("—".to_string(), |x| format!("{x:.4}"))
        };
        let flag = |v: &Value, k: &str| match v.get(k) {
            Some(Value::Bool(true)) => "VULNERABLE",
            Some(Value::Bool(false)) => "not vulnerable",
            _ => "not determined",
        };
        let mut t = String::new();
        let _ = writeln!(
            t,
            "{} — parametric-roll screening, condition {condition:?}",
            ship.name
        );
        let l1 = &s.level1;
        let _ = writeln!(
            t,
            "Level 1 ({}): ΔGM1 {} m, GM {} m, ΔGM1/GM {} vs R_PR {} → {}",
            l1.get("method").and_then(Value::as_str).unwrap_or("?"),
            num(l1, "delta_gm_m"),
            num(l1, "gm_m"),
            num(l1, "ratio"),
            num(l1, "r_pr"),
            flag(l1, "vulnerable")
        );
        for (k, name) in [
            ("waterplane_inertia", "method (a) waterplane inertias"),
            ("direct_wave", "method (b) wave λ = L"),
        ] {
            if let Some(m) = l1.get(k).filter(|m| !m.is_null()) {
                let _ = writeln!(
                    t,
                    "  {name}: ΔGM1 {} m, ratio {} → {}",
                    num(m, "delta_gm_m"),
                    num(m, "ratio"),
                    flag(m, "vulnerable")
                );
            }
        }
        if let Some(p) = l1.get("precondition") {
            let _ = writeln!(
                t,
                "  method (a) precondition (V_D − V)/(A_W (D − d)) = {} (needs ≥ {})",
                num(p, "value"),
                num(p, "required")
            );
        }
        let l2 = &s.level2;
        let _ = writeln!(
            t,
            "Level 2: C1 {} (≤ {}), C2 {} (≤ {}) → {}",
            num(l2, "c1"),
            num(l2, "r_pr0"),
            num(l2, "c2"),
            num(l2, "r_pr1"),
            flag(l2, "vulnerable")
        );
        if let Some(Value::Array(cases)) = l2.get("c2_cases") {
            for c in cases {
                let _ = writeln!(
                    t,
                    "  C2 {:<10} K = {:<5} {:>6} kn  C2 = {}",
                    c.get("heading").and_then(Value::as_str).unwrap_or(""),
                    num(c, "speed_factor"),
                    num(c, "speed_kn"),
                    num(c, "c2")
                );
            }
        }
        let td = &s.time_domain;
        if td.get("evaluated") == Some(&Value::Bool(true)) {
            let _ = writeln!(
                t,
                "Time domain (1-DOF, GZ in waves λ = L): worst {} seas at {} kn, H {} m: roll {}°, onset after {} encounter periods",
                td.get("heading").and_then(Value::as_str).unwrap_or("?"),
                num(td, "speed_kn"), num(td, "wave_height_m"), num(td, "roll_amplitude_deg"), num(td, "onset_periods")
            );
        } else {
            let _ = writeln!(
                t,
                "Time domain: not evaluated ({})",
                td.get("reason").and_then(Value::as_str).unwrap_or("")
            );
        }
        let _ = writeln!(
            t,
            "Ince–Strutt operating points (ζ = {:.4}):",
            s.ince_strutt.zeta
        );
        for p in &s.ince_strutt.operating_points {
            let _ = writeln!(
                t,
                "  {:<40} ω_e/ω_φ {:.3}, h {:.4}",
                p.label, p.frequency_ratio, p.h
            );
        }
        let _ = writeln!(t, "Unconfirmed:");
        for u in &s.unconfirmed {
            let _ = writeln!(t, "  - {u}");
        }
        t
    };
    Ok(Outcome {
        stdout: stdout + "\n",
        warnings,
        status: if vulnerable {
            Status::CriterionFailed
        } else {
            Status::Success
        },
    })
}
