//! `intact paramroll`: parametric-roll screening of one condition (MSC.1/Circ.1627,
//! parametric rolling): Level 1 (both methods), Level 2 (C1, C2), the time-domain onset map, the
//! Ince–Strutt chart with the operating points. The exit code comes from the typed verdict
//! ([`intact::paramroll::verdict`]): 0 not vulnerable, 1 vulnerable or not assessed.

use crate::cli::config::RuleSource;
use crate::cli::json::{input_file, json_text};
use crate::cli::{Outcome, Status};
use intact::assessment::inputs::ship_input_files;
use intact::assessment::stages::screen_case_observed;
use intact::assessment::ShipModel;
use intact::hydrostatics::tanks::load_ship;
use intact::paramroll::level1::Level1Method;
use intact::paramroll::rules::ParamRollRules;
use intact::paramroll::screen::TimeDomainSettings;
use intact::paramroll::verdict::{CheckVerdict, Vulnerability};
use intact::progress::Progress;
use std::fmt::Write;
use std::path::Path;

pub fn run(
    ship_path: &Path,
    condition: &str,
    rules: &RuleSource,
    json: bool,
    progress: &dyn Progress,
) -> anyhow::Result<Outcome> {
    let rules_source = rules;
    let rules = match rules {
        RuleSource::File(p) => ParamRollRules::load(p)?,
        RuleSource::Builtin(_) => ParamRollRules::builtin()?,
    };
    let ship = load_ship(ship_path)?;
    let model = ShipModel::new(&ship);
    let case = model.case_named(condition)?;
    let s = screen_case_observed(
        &model,
        &case,
        &rules,
        &TimeDomainSettings::default(),
        progress,
    )?;
    let mut warnings = ship.warnings.clone();
    warnings.extend(s.warnings.iter().cloned());
    let stdout = if json {
        let mut inputs = ship_input_files(&ship);
        inputs.push(match rules_source {
            RuleSource::File(p) => input_file("rule file", p),
            RuleSource::Builtin(_) => {
                let b = intact::rules::builtin::find(intact::rules::builtin::PARAMETRIC_ROLL)?;
                intact::assessment::inputs::InputFile {
                    role: "rule file",
                    path: b.label(),
                    sha256: Some(b.sha256()),
                }
            }
        });
        json_text("paramroll", &inputs, &warnings, &s)?
    } else {
        let num = |x: Option<f64>| {
            x.filter(|x| x.is_finite())
                .map_or("—".to_string(), |x| format!("{x:.4}"))
        };
        let flag = |vulnerable: bool| match vulnerable {
            true => "VULNERABLE",
            false => "not vulnerable",
        };
        let mut t = String::new();
        let _ = writeln!(
            t,
            "{} — parametric-roll screening, condition {condition:?}",
            ship.name
        );
        let _ = writeln!(t, "{}", s.free_surface.text);
        let l1 = &s.level1;
        let method = |m: Level1Method| match m {
            Level1Method::WaterplaneInertia => "waterplane_inertia",
            Level1Method::DirectWave => "direct_wave",
        };
        let _ = writeln!(
            t,
            "Level 1 ({}): ΔGM1 {} m, GM {} m, ΔGM1/GM {} vs R_PR {} → {}",
            method(l1.method),
            num(Some(l1.delta_gm_m)),
            num(Some(l1.gm_m)),
            num(Some(l1.ratio)),
            num(Some(l1.r_pr)),
            flag(l1.vulnerable)
        );
        for (m, name) in [
            (
                l1.waterplane_inertia.as_ref(),
                "method (a) waterplane inertias",
            ),
            (Some(&l1.direct_wave), "method (b) wave λ = L"),
        ] {
            if let Some(m) = m {
                let _ = writeln!(
                    t,
                    "  {name}: ΔGM1 {} m, ratio {} → {}",
                    num(Some(m.delta_gm_m)),
                    num(Some(m.ratio)),
                    flag(m.vulnerable)
                );
            }
        }
        let p = &l1.precondition;
        let _ = writeln!(
            t,
            "  method (a) precondition (V_D − V)/(A_W (D − d)) = {} (needs ≥ {})",
            num(Some(p.value)),
            num(Some(p.required))
        );
        let v = &s.verdict;
        let check = |c: &CheckVerdict| {
            let value = c.value.map_or("—".to_string(), |x| format!("{x:.4}"));
            let info = match (c.value, &c.verdict) {
                (Some(_), Vulnerability::NotAssessed { .. }) => ", information only",
                _ => "",
            };
            format!(
                "{} {value} (≤ {:.4}{info}) → {}",
                c.check,
                c.threshold,
                c.verdict.words()
            )
        };
        let _ = writeln!(t, "Level 2: {}", check(&v.level2.c1));
        let _ = writeln!(t, "         {}", check(&v.level2.c2));
        let _ = writeln!(t, "  → Level 2 {}", v.level2.verdict.words());
        for c in s.level2.checks.iter().flat_map(|l2| &l2.c2_cases) {
            let _ = writeln!(
                t,
                "  C2 {:<10} K = {:<5} {:>6} kn  C2 = {}",
                c.heading.name(),
                num(Some(c.speed_factor)),
                num(Some(c.speed_kn)),
                num(Some(c.c2))
            );
        }
        let td = &s.time_domain;
        match &td.worst {
            Some(w) => {
                let _ = writeln!(
                    t,
                    "Time domain (1-DOF, GZ in waves λ = L): worst {} seas at {} kn, H {} m: roll {}°, {}",
                    w.heading,
                    num(Some(w.speed_kn)),
                    num(Some(w.wave_height_m)),
                    num(Some(w.roll_amplitude_deg)),
                    match w.onset_periods {
                        Some(n) => format!("onset after {n:.0} encounter periods"),
                        None => "no onset of parametric roll in the simulated time".to_string(),
                    }
                );
            }
            None => {
                let _ = writeln!(
                    t,
                    "Time domain: not evaluated ({})",
                    td.reason.as_deref().unwrap_or("")
                );
            }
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
        let _ = writeln!(t, "Roll damping: {}", v.damping.text);
        let _ = writeln!(
            t,
            "Verdict: {} (decided by {})",
            v.overall.words(),
            match v.decided_by {
                intact::paramroll::verdict::DecidedBy::Level1 => "Level 1",
                intact::paramroll::verdict::DecidedBy::Level2 => "Level 2",
            }
        );
        let _ = writeln!(t, "Unconfirmed:");
        for u in &s.unconfirmed {
            let _ = writeln!(t, "  - {u}");
        }
        t
    };
    Ok(Outcome {
        stdout: stdout + "\n",
        warnings,
        status: match s.verdict.overall.exit_code() {
            0 => Status::Success,
            _ => Status::CriterionFailed,
        },
    })
}
