//! Tests of the `[damping]` and `[condition.damping]` tables.

use super::tests_parse::{invalid, line_of, parse, BASE};
use super::*;
use std::f64::consts::PI;

#[test]
fn ship_table_serves_every_condition_without_its_own() {
    let text = format!(
        "{BASE}[damping]\nb1_per_inertia_1_s = 8.3e-4\nb2_per_inertia = 0.097\nsource = \"KVLCC2 run 21337\"\n"
    );
    let s = parse(&text).unwrap();
    for c in &s.conditions {
        let d = c.damping.as_ref().unwrap();
        assert_eq!(d.scope, DampingScope::Ship);
        assert_eq!(
            d.form,
            MeasuredForm::LinearQuadratic {
                b1_per_inertia_1_s: 8.3e-4,
                b2_per_inertia: 0.097
            }
        );
        assert_eq!(d.source.as_deref(), Some("KVLCC2 run 21337"));
    }
}

#[test]
fn a_condition_table_or_ratio_overrides_the_ship_table() {
    // `[condition.damping]` after the second [[condition]] belongs to "light".
    let text = BASE.replace(
        "kg = 6.0\n",
        "kg = 6.0\nroll_damping_ratio = 0.02\n",
    ) + "[condition.damping]\nzeta_table = [[5.0, 0.01], [10, 0.015], [20.0, 0.025]]\n[damping]\nb1_per_inertia_1_s = 1e-3\nb2_per_inertia = 0.0\n";
    let s = parse(&text).unwrap();
    let design = &s.conditions[0];
    assert_eq!(
        (design.roll_damping_ratio, &design.damping),
        (Some(0.02), &None)
    );
    let light = s.conditions[1].damping.as_ref().unwrap();
    assert_eq!(light.scope, DampingScope::Condition);
    let MeasuredForm::ZetaTable {
        rows,
        zeta1,
        b2_per_inertia,
    } = &light.form
    else {
        panic!("{light:?}")
    };
    // The rows lie on ζ = 0.005 + 0.001·φ_deg exactly: ζ1 = 0.005 and the slope per rad is
    // 0.001·180/π, so b2/I = (3π/4)·slope.
    assert_eq!(rows.len(), 3);
    assert!((zeta1 - 0.005).abs() < 1e-12, "{zeta1}");
    let slope = 0.001 * 180.0 / PI;
    assert!((b2_per_inertia / (0.75 * PI * slope) - 1.0).abs() < 1e-12);
}

#[test]
fn bad_tables_name_key_condition_and_line() {
    let cases: &[(&str, &str, &str)] = &[
        // (table text, key, reason fragment)
        (
            "[damping]\nb1_per_inertia_1_s = 1e-3\nb2_per_inertia = -0.05\n",
            "damping.b2_per_inertia",
            "not free decay",
        ),
        (
            "[damping]\nb1_per_inertia_1_s = -1e-3\nb2_per_inertia = 0.05\n",
            "damping.b1_per_inertia_1_s",
            "≥ 0",
        ),
        (
            "[damping]\nb1_per_inertia_1_s = 1e-3\n",
            "damping.b2_per_inertia",
            "without b2_per_inertia",
        ),
        (
            "[damping]\nb1_per_inertia_1_s = 0.0\nb2_per_inertia = 0.0\n",
            "damping.b1_per_inertia_1_s",
            "roll_damping_ratio = 0",
        ),
        (
            "[damping]\nzeta_table = [[10.0, 0.02], [5.0, 0.01]]\n",
            "damping.zeta_table",
            "does not increase",
        ),
        (
            "[damping]\nzeta_table = [[5.0, 0.02]]\n",
            "damping.zeta_table",
            "at least two rows",
        ),
        (
            "[damping]\nzeta_table = [[5.0, 0.02], [10.0]]\n",
            "damping.zeta_table",
            "row 2 has 1 numbers",
        ),
        (
            "[damping]\nzeta_table = [[5.0, 0.02], [10.0, 1.5]]\n",
            "damping.zeta_table",
            "(0, 1)",
        ),
        (
            "[damping]\nzeta_table = [[5.0, 0.03], [10.0, 0.02]]\n",
            "damping.zeta_table",
            "ζ falls with amplitude",
        ),
        (
            "[damping]\nzeta_table = [[5.0, 0.01], [10.0, 0.02]]\nb2_per_inertia = 0.1\n",
            "damping.zeta_table",
            "not both",
        ),
        (
            "[damping]\nsource = \"test\"\n",
            "damping",
            "gives no damping",
        ),
        (
            "[damping]\nsource = \" \"\nb1_per_inertia_1_s = 1e-3\nb2_per_inertia = 0.0\n",
            "damping.source",
            "must not be empty",
        ),
    ];
    for (table, key, fragment) in cases {
        let text = format!("{BASE}{table}");
        let (k, c, line, reason) = invalid(&text);
        assert_eq!((k.as_str(), c), (*key, None), "{table}: {reason}");
        assert!(reason.contains(fragment), "{table}: {reason}");
        // The line of the offending value: the key named (or, for a missing partner, the
        // key given), the table header when the table as a whole is wrong.
        let last = k.rsplit('.').next().unwrap();
        let want = if k == "damping" {
            line_of(&text, "[damping]")
        } else if text.contains(&format!("{last} =")) {
            line_of(&text, &format!("{last} ="))
        } else {
            line_of(&text, "b1_per_inertia_1_s =")
        };
        assert_eq!(line, Some(want), "{table}: {reason}");
    }
    // In a condition: the key, the condition and the line of the value.
    let text =
        format!("{BASE}[condition.damping]\nb1_per_inertia_1_s = 1e-3\nb2_per_inertia = -0.1\n");
    let (k, c, line, _) = invalid(&text);
    assert_eq!(
        (k.as_str(), c.as_deref(), line),
        (
            "condition.damping.b2_per_inertia",
            Some("light"),
            Some(line_of(&text, "b2_per_inertia"))
        )
    );
    // Both a ratio and a table in one condition.
    let text = format!("{BASE}roll_damping_ratio = 0.03\n[condition.damping]\nb1_per_inertia_1_s = 1e-3\nb2_per_inertia = 0.1\n");
    let (k, c, line, reason) = invalid(&text);
    assert_eq!(
        (k.as_str(), c.as_deref()),
        ("condition.damping", Some("light"))
    );
    assert_eq!(line, Some(line_of(&text, "roll_damping_ratio")));
    assert!(reason.contains("not both"), "{reason}");
}

#[test]
fn an_unknown_damping_key_is_a_toml_error_with_its_line() {
    let text = format!("{BASE}[damping]\nb1_per_inertia = 1e-3\nb2_per_inertia = 0.1\n");
    match parse(&text) {
        Err(ShipError::Toml { at, message, .. }) => {
            assert_eq!(at.map(|a| a.line), Some(line_of(&text, "b1_per_inertia =")));
            assert!(message.contains("b1_per_inertia"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}
