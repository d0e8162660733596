//! Free roll-decay records: reading, peak detection and damping identification
//! (logarithmic decrement; Bertin's N as in MSC.1/Circ.1200 §4.6, three-step procedure step 1).
//!
//! Definitions used by [`fit_decay`]:
//! * extremes e_n (alternating sign) after release, each refined by a least-squares parabola
//!   through the samples within ±5 % of the period around it;
//! * amplitude h_n = |e_n − e_{n+1}|/2 (half peak-to-peak: free of a constant offset) at
//!   t = (t_n + t_{n+1})/2; consecutive h_n are half a period apart;
//! * decrement per half cycle δ = ln(h_n/h_{n+1}) and ζ = δ/√(π² + δ²) (exact for linear
//!   damping), at the mean amplitude φ_m = (h_n + h_{n+1})/2;
//! * Bertin: Δφ per half cycle = N·φ_m², φ in degrees, N in 1/deg;
//! * linear + quadratic model by equivalent linearisation (damping.rs):
//!   ζ(φ_m) = ζ1 + (4/(3π))·(b2/I)·φ_m (φ_m in rad), fitted by least squares; then
//!   b1/I = 2 ζ1 ω0 (1/s) and b2/I (1/rad, scale-free), I the total roll inertia;
//! * periods: damped period from a least-squares line through the extreme times
//!   (slope T_d/2, one common slope over the runs of accepted half-periods); natural period
//!   T0 = T_d·√(1 − ζ̄²); full scale = model × √scale.
//!
//! Only free decay is used:
//! * an optional time window (`from_s`, `to_s`, inside the record) cuts the record first;
//! * a half-period (extreme to extreme) that departs from the median half-period by more
//!   than `max_half_period_deviation` (default 10 %) is not free decay (the model touched,
//!   the carriage stopping, the record's end) and is rejected with both amplitudes it bounds;
//!   decrements are taken only across two accepted, consecutive half-periods;
//! * the fit warns when it is unphysical (b2 < 0, ζ1 < 0, a ζ outside (0, 1)) or rests on
//!   fewer than [`FEW_DECREMENTS`] decrements.

use crate::numeric::least_squares_line;
use serde::Serialize;
use std::f64::consts::PI;
use std::path::Path;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum DecayError {
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: no header line")]
    NoHeader { file: String },
    /// `header` describes the first line without quoting it unless it looks like column
    /// names (see `snippet`).
    #[error("{file}: column '{column}' not in the header ({header})")]
    MissingColumn {
        file: String,
        column: String,
        header: String,
    },
    /// `text` is the field, already quoted and cut by `snippet::quote_token`.
    #[error("{file}:{line}: column '{column}': {text} is not a number")]
    BadNumber {
        file: String,
        line: usize,
        column: String,
        text: String,
    },
    #[error("{file}:{line}: column '{column}': the value is not a finite number")]
    NotFinite {
        file: String,
        line: usize,
        column: String,
    },
    #[error("{file}:{line}: time {time} does not increase")]
    TimeNotIncreasing {
        file: String,
        line: usize,
        time: f64,
    },
    #[error(
        "record has {found} extremes above {min_amplitude_deg}° after release; need at least 4"
    )]
    TooFewPeaks {
        found: usize,
        min_amplitude_deg: f64,
    },
    #[error("record needs at least 10 samples, has {0}")]
    TooShort(usize),
    #[error("scale factor {0} must be finite and ≥ 1 (1 = full scale)")]
    BadScale(f64),
    #[error(
        "time window {from_s} … {to_s} s: {reason} (the record runs {start_s:.3} … {end_s:.3} s)"
    )]
    BadWindow {
        from_s: f64,
        to_s: f64,
        start_s: f64,
        end_s: f64,
        reason: &'static str,
    },
    #[error("half-period tolerance {0} must be a fraction in (0, 1)")]
    BadTolerance(f64),
    #[error("only {accepted} of {total} half-periods lie within {tolerance_percent} % of the median {median_s:.4} s and no two consecutive ones remain: the record is not free decay (choose its free part with --from/--to)")]
    TooFewFreeCycles {
        accepted: usize,
        total: usize,
        tolerance_percent: f64,
        median_s: f64,
    },
}

/// Fewer decrements than this make a fit weak (warned).
pub(crate) const FEW_DECREMENTS: usize = 5;

/// Angle unit of the heel column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleUnit {
    Rad,
    Deg,
}

/// A free-decay record (model or full scale as recorded).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DecayRecord {
    pub time_s: Vec<f64>,
    pub phi_rad: Vec<f64>,
}

/// Reads a CSV with a header line, taking the columns named `time_col` and `phi_col`.
pub fn read_decay_csv(
    path: &Path,
    time_col: &str,
    phi_col: &str,
    unit: AngleUnit,
) -> Result<DecayRecord, DecayError> {
    let file = path.display().to_string();
    let text = crate::read_limit::read_text(path, crate::read_limit::MAX_TABLE_BYTES).map_err(
        |source| DecayError::Io {
            file: file.clone(),
            source,
        },
    )?;
    parse_decay_csv(&text, &file, time_col, phi_col, unit)
}

/// As [`read_decay_csv`] on text; `file` names it in errors.
pub fn parse_decay_csv(
    text: &str,
    file: &str,
    time_col: &str,
    phi_col: &str,
    unit: AngleUnit,
) -> Result<DecayRecord, DecayError> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines
        .next()
        .ok_or(DecayError::NoHeader { file: file.into() })?;
    let names: Vec<&str> = header
        .split(',')
        .map(|s| s.trim().trim_matches('"'))
        .collect();
    let col = |c: &str| {
        names
            .iter()
            .position(|n| *n == c)
            .ok_or_else(|| DecayError::MissingColumn {
                file: file.into(),
                column: c.into(),
                header: describe_header(&names),
            })
    };
    let (it, ip) = (col(time_col)?, col(phi_col)?);
    let mut rec = DecayRecord {
        time_s: Vec::new(),
        phi_rad: Vec::new(),
    };
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').collect();
        let get = |k: usize, name: &str| -> Result<f64, DecayError> {
            let t = fields.get(k).map(|s| s.trim()).unwrap_or("");
            match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                // Named without echoing the token: output never shows a non-finite number.
                Ok(_) => Err(DecayError::NotFinite {
                    file: file.into(),
                    line: i + 1,
                    column: name.into(),
                }),
                Err(_) => Err(DecayError::BadNumber {
                    file: file.into(),
                    line: i + 1,
                    column: name.into(),
                    text: crate::snippet::quote_token(t),
                }),
            }
        };
        let t = get(it, time_col)?;
        let p = get(ip, phi_col)?;
        if let Some(&last) = rec.time_s.last() {
            if t <= last {
                return Err(DecayError::TimeNotIncreasing {
                    file: file.into(),
                    line: i + 1,
                    time: t,
                });
            }
        }
        rec.time_s.push(t);
        rec.phi_rad.push(match unit {
            AngleUnit::Rad => p,
            AngleUnit::Deg => p.to_radians(),
        });
    }
    Ok(rec)
}

/// The header's names when every one looks like a column name (letters, digits and
/// `_ - . ( ) [ ] / ° %`, at most 32 characters, at most 64 columns); otherwise only how many
/// fields the line has, so the first line of a file of another kind is not echoed.
fn describe_header(names: &[&str]) -> String {
    let looks_like_a_name = |n: &&str| {
        (1..=32).contains(&n.chars().count())
            && n.chars()
                .all(|c| c.is_alphanumeric() || "_-.()[]/°%".contains(c))
    };
    if names.len() <= 64 && names.iter().all(looks_like_a_name) {
        format!("columns: {}", names.join(", "))
    } else {
        format!(
            "the first line, {} comma-separated field(s), is not a row of column names",
            names.len()
        )
    }
}

/// Options of [`fit_decay_with`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DecayOptions {
    /// Extremes smaller than this (from the offset) end the record, deg.
    pub min_amplitude_deg: f64,
    /// Extremes skipped after the largest one (the release is not a free extreme).
    pub skip_after_release: usize,
    /// A half-period departing from the median by more than this fraction is rejected.
    pub max_half_period_deviation: f64,
    /// Time window in record time, s (either end open).
    pub from_s: Option<f64>,
    pub to_s: Option<f64>,
}

/// Default half-period tolerance: 10 % of the median. The roll period of a ship hardly
/// changes with amplitude (a few per cent at 20°–30° on a hardening or softening GZ), while
/// a disturbed half-cycle is typically off by tens of per cent.
pub(crate) const DEFAULT_HALF_PERIOD_TOLERANCE: f64 = 0.10;

impl Default for DecayOptions {
    fn default() -> Self {
        Self {
            min_amplitude_deg: 0.5,
            skip_after_release: 1,
            max_half_period_deviation: DEFAULT_HALF_PERIOD_TOLERANCE,
            from_s: None,
            to_s: None,
        }
    }
}

/// A half-period left out of the fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct RejectedHalfPeriod {
    /// Times of the two extremes (record time), s.
    pub from_s: f64,
    pub to_s: f64,
    /// (half-period − median)/median.
    pub deviation: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Peak {
    /// Record time (model scale when the record is), s.
    pub time_s: f64,
    pub heel_deg: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
pub struct ZetaPoint {
    pub amplitude_deg: f64,
    pub zeta: f64,
}

/// Result of [`fit_decay`].
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct DecayFit {
    pub scale_factor: f64,
    /// Damped period in the record's scale and at full scale, s.
    pub period_model_s: f64,
    pub period_s: f64,
    /// Natural (undamped) period at full scale, T_d √(1 − ζ̄²).
    pub natural_period_s: f64,
    pub zeta_vs_amplitude: Vec<ZetaPoint>,
    pub bertin_n_vs_amplitude: Vec<super::damping::BertinPoint>,
    /// Linear part ζ1 of ζ(φ) = ζ1 + (4/(3π))(b2/I) φ.
    pub zeta1: f64,
    /// b1/I at full scale (1/s); the record-scale value is this × √scale.
    pub b1_per_inertia_1_s: f64,
    /// b2/I (1/rad), the same at every scale.
    pub b2_per_inertia: f64,
    /// Extremes found (record time), offset of the record, deg.
    pub peaks: Vec<Peak>,
    pub offset_deg: f64,
    /// The time range analysed (record time), s.
    pub window_s: [f64; 2],
    /// Median half-period of the extremes (record time), s, and the tolerance applied.
    pub median_half_period_s: f64,
    pub max_half_period_deviation: f64,
    pub rejected_half_periods: Vec<RejectedHalfPeriod>,
    /// Why the fit may not be trusted (unphysical, weak, cycles rejected).
    pub warnings: Vec<String>,
}

impl DecayFit {
    /// Dimensional (b1 N·m·s, b2 N·m·s²) for a full-scale total inertia in kg·m².
    pub fn dimensional(&self, inertia_kgm2: f64) -> super::damping::LinQuad {
        super::damping::LinQuad {
            b1: self.b1_per_inertia_1_s * inertia_kgm2,
            b2: self.b2_per_inertia * inertia_kgm2,
        }
    }
}

/// [`fit_decay_with`] and default options.
pub fn fit_decay(record: &DecayRecord, scale_factor: f64) -> Result<DecayFit, DecayError> {
    fit_decay_with(record, scale_factor, &DecayOptions::default())
}

/// Identifies period and damping from a free decay; see the module doc for the definitions.
pub fn fit_decay_with(
    record: &DecayRecord,
    scale_factor: f64,
    opt: &DecayOptions,
) -> Result<DecayFit, DecayError> {
    if !(scale_factor.is_finite() && scale_factor >= 1.0) {
        return Err(DecayError::BadScale(scale_factor));
    }
    let tol = opt.max_half_period_deviation;
    if !(tol > 0.0 && tol < 1.0) {
        return Err(DecayError::BadTolerance(tol));
    }
    let (t, p) = window(record, opt)?;
    if t.len() < 10 {
        return Err(DecayError::TooShort(t.len()));
    }
    let release = (0..p.len())
        .max_by(|&a, &b| p[a].abs().total_cmp(&p[b].abs()))
        .unwrap_or(0);
    let tail = &p[release..];
    let offset = tail.iter().sum::<f64>() / tail.len() as f64;
    let min_amp = opt.min_amplitude_deg.to_radians();
    let hyst = 0.5 * min_amp;
    // Segment by sign of (φ − offset) with hysteresis; the extreme of each segment.
    let mut idx: Vec<usize> = Vec::new();
    let mut sign = (p[release] - offset).signum();
    let mut best = release;
    for i in release..p.len() {
        let v = p[i] - offset;
        if v * sign < -hyst {
            idx.push(best);
            sign = -sign;
            best = i;
        } else if v * sign > (p[best] - offset) * sign {
            best = i;
        }
    }
    // The last segment is kept only if the record crossed back (complete half cycle).
    let idx: Vec<usize> = idx
        .into_iter()
        .skip(opt.skip_after_release)
        .take_while(|&i| (p[i] - offset).abs() >= min_amp)
        .collect();
    let too_few = |found| DecayError::TooFewPeaks {
        found,
        min_amplitude_deg: opt.min_amplitude_deg,
    };
    if idx.len() < 4 {
        return Err(too_few(idx.len()));
    }
    // Rough half period in samples → parabola window ±5 % of the period.
    let half_samples = (idx[idx.len() - 1] - idx[0]) as f64 / (idx.len() - 1) as f64;
    let w = ((0.1 * half_samples).round() as usize).max(2);
    let peaks: Vec<Peak> = idx
        .iter()
        .map(|&i| {
            let (tp, vp) = parabola_vertex(t, p, i, w);
            Peak {
                time_s: tp,
                heel_deg: vp.to_degrees(),
            }
        })
        .collect();

    // Free half-periods: within `tol` of the median.
    let half: Vec<f64> = peaks
        .windows(2)
        .map(|w| w[1].time_s - w[0].time_s)
        .collect();
    let median = median(&half);
    let accepted: Vec<bool> = half
        .iter()
        .map(|h| ((h - median) / median).abs() <= tol)
        .collect();
    let rejected: Vec<RejectedHalfPeriod> = half
        .iter()
        .enumerate()
        .filter(|(k, _)| !accepted[*k])
        .map(|(k, h)| RejectedHalfPeriod {
            from_s: peaks[k].time_s,
            to_s: peaks[k + 1].time_s,
            deviation: (h - median) / median,
        })
        .collect();

    // Damped period: t_n = t0,run + n T_d/2 with one slope over the runs of accepted
    // half-periods (each run its own intercept).
    let (mut num, mut den) = (0.0, 0.0);
    let mut k = 0;
    while k < half.len() {
        if !accepted[k] {
            k += 1;
            continue;
        }
        let start = k;
        while k < half.len() && accepted[k] {
            k += 1;
        }
        // Extremes start..=k bound the accepted half-periods start..k.
        let run = &peaks[start..=k];
        let n = run.len() as f64;
        let (sx, sy) = (
            (0..run.len()).map(|j| j as f64).sum::<f64>(),
            run.iter().map(|q| q.time_s).sum::<f64>(),
        );
        let sxx = (0..run.len()).map(|j| (j * j) as f64).sum::<f64>();
        let sxy = run
            .iter()
            .enumerate()
            .map(|(j, q)| j as f64 * q.time_s)
            .sum::<f64>();
        num += n * sxy - sx * sy;
        den += n * sxx - sx * sx;
    }
    // Amplitudes of accepted half-periods; decrements across two consecutive ones.
    let mut zeta_pts = Vec::with_capacity(half.len());
    let mut bertin = Vec::with_capacity(half.len());
    for k in 0..half.len().saturating_sub(1) {
        if !(accepted[k] && accepted[k + 1]) {
            continue;
        }
        let h0 = 0.5 * (peaks[k].heel_deg - peaks[k + 1].heel_deg).abs();
        let h1 = 0.5 * (peaks[k + 1].heel_deg - peaks[k + 2].heel_deg).abs();
        let d = (h0 / h1).ln();
        let m = 0.5 * (h0 + h1);
        zeta_pts.push(ZetaPoint {
            amplitude_deg: m,
            zeta: d / (PI * PI + d * d).sqrt(),
        });
        bertin.push(super::damping::BertinPoint {
            amplitude_deg: m,
            n_per_deg: (h0 - h1) / (m * m),
        });
    }
    if zeta_pts.is_empty() || den <= 0.0 {
        return Err(DecayError::TooFewFreeCycles {
            accepted: accepted.iter().filter(|a| **a).count(),
            total: half.len(),
            tolerance_percent: 100.0 * tol,
            median_s: median,
        });
    }
    let period_model = 2.0 * num / den;
    // ζ = ζ1 + c φ (φ in rad).
    let pts: Vec<(f64, f64)> = zeta_pts
        .iter()
        .map(|z| (z.amplitude_deg.to_radians(), z.zeta))
        .collect();
    let line = least_squares_line(&pts).expect("at least one decrement");
    let (zeta1, c) = (line.intercept, line.slope);
    let zeta_mean = pts.iter().map(|q| q.1).sum::<f64>() / pts.len() as f64;
    let natural_model = period_model * (1.0 - zeta_mean * zeta_mean).sqrt();
    let omega0_model = 2.0 * PI / natural_model;
    let root = scale_factor.sqrt();
    let b2_per_inertia = 3.0 * PI / 4.0 * c;
    let warnings = fit_warnings(&zeta_pts, zeta1, b2_per_inertia, &rejected, median, tol);
    Ok(DecayFit {
        scale_factor,
        period_model_s: period_model,
        period_s: period_model * root,
        natural_period_s: natural_model * root,
        zeta_vs_amplitude: zeta_pts,
        bertin_n_vs_amplitude: bertin,
        zeta1,
        b1_per_inertia_1_s: 2.0 * zeta1 * omega0_model / root,
        b2_per_inertia,
        peaks,
        offset_deg: offset.to_degrees(),
        window_s: [t[0], t[t.len() - 1]],
        median_half_period_s: median,
        max_half_period_deviation: tol,
        rejected_half_periods: rejected,
        warnings,
    })
}

/// The samples inside the options' time window (the whole record without one).
fn window<'a>(
    record: &'a DecayRecord,
    opt: &DecayOptions,
) -> Result<(&'a [f64], &'a [f64]), DecayError> {
    let (t, p) = (&record.time_s[..], &record.phi_rad[..]);
    if opt.from_s.is_none() && opt.to_s.is_none() {
        return Ok((t, p));
    }
    let (start, end) = match (t.first(), t.last()) {
        (Some(a), Some(b)) => (*a, *b),
        _ => return Err(DecayError::TooShort(0)),
    };
    let (from, to) = (opt.from_s.unwrap_or(start), opt.to_s.unwrap_or(end));
    let bad = |reason| {
        Err(DecayError::BadWindow {
            from_s: from,
            to_s: to,
            start_s: start,
            end_s: end,
            reason,
        })
    };
    if !(from.is_finite() && to.is_finite()) {
        return bad("the ends must be finite");
    }
    if from >= to {
        return bad("--from must be before --to");
    }
    if from < start || to > end {
        return bad("the window must lie inside the record");
    }
    let lo = t.partition_point(|&x| x < from);
    let hi = t.partition_point(|&x| x <= to);
    Ok((&t[lo..hi], &p[lo..hi]))
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

fn fit_warnings(
    zeta: &[ZetaPoint],
    zeta1: f64,
    b2_per_inertia: f64,
    rejected: &[RejectedHalfPeriod],
    median: f64,
    tol: f64,
) -> Vec<String> {
    let mut w = Vec::new();
    if !rejected.is_empty() {
        let list = rejected
            .iter()
            .map(|r| {
                format!(
                    "{:.2}–{:.2} s ({:+.0} %)",
                    r.from_s,
                    r.to_s,
                    100.0 * r.deviation
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        w.push(format!(
            "{} half-period(s) depart more than {:.0} % from the median {median:.4} s and are not used (not free decay): {list}",
            rejected.len(),
            100.0 * tol
        ));
    }
    if b2_per_inertia < 0.0 {
        w.push(format!(
            "unphysical fit: b2/I = {b2_per_inertia:.5} 1/rad < 0 (ζ falls with amplitude); part of the record is probably not free decay: choose the free part with --from/--to"
        ));
    }
    if zeta1 < 0.0 {
        w.push(format!(
            "unphysical fit: ζ1 = {zeta1:.5} < 0 (the linear part); the decrements are too scattered or the record is not free decay"
        ));
    }
    if let Some(z) = zeta.iter().find(|z| !(z.zeta > 0.0 && z.zeta < 1.0)) {
        w.push(format!(
            "unphysical decrement: ζ = {:.5} at {:.3}° lies outside (0, 1) (the amplitude grew or fell by more than critical damping allows)",
            z.zeta, z.amplitude_deg
        ));
    }
    if zeta.len() < FEW_DECREMENTS {
        w.push(format!(
            "only {} decrement(s): too few cycles for a reliable fit of ζ against amplitude",
            zeta.len()
        ));
    }
    w
}

/// Vertex of the least-squares parabola through samples i−w..=i+w (in range); the sample
/// itself when the fit is degenerate or its vertex falls outside the window.
fn parabola_vertex(t: &[f64], p: &[f64], i: usize, w: usize) -> (f64, f64) {
    let lo = i.saturating_sub(w);
    let hi = (i + w).min(t.len() - 1);
    if hi - lo < 2 {
        return (t[i], p[i]);
    }
    let t0 = t[i];
    // Normal equations for p = a + b x + c x², x = t − t0.
    let mut s = [0.0f64; 5];
    let mut r = [0.0f64; 3];
    for k in lo..=hi {
        let x = t[k] - t0;
        let mut xp = 1.0;
        for (j, sj) in s.iter_mut().enumerate() {
            *sj += xp;
            if j < 3 {
                r[j] += xp * p[k];
            }
            xp *= x;
        }
    }
    let m = nalgebra::Matrix3::new(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
    let Some(sol) = m.lu().solve(&nalgebra::Vector3::new(r[0], r[1], r[2])) else {
        return (t[i], p[i]);
    };
    let (a, b, c) = (sol[0], sol[1], sol[2]);
    if c == 0.0 {
        return (t[i], p[i]);
    }
    let x = -b / (2.0 * c);
    if x < t[lo] - t0 || x > t[hi] - t0 {
        return (t[i], p[i]);
    }
    (t0 + x, a + b * x + c * x * x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::integrate::rk4_step;
    use nalgebra::Vector2;

    fn sampled<F: Fn(f64) -> f64>(f: F, dt: f64, n: usize) -> DecayRecord {
        DecayRecord {
            time_s: (0..n).map(|k| k as f64 * dt).collect(),
            phi_rad: (0..n).map(|k| f(k as f64 * dt)).collect(),
        }
    }

    #[test]
    fn exact_damped_cosine_recovers_zeta_and_period() {
        let (zeta, t0): (f64, f64) = (0.03, 2.5);
        let w0 = 2.0 * PI / t0;
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        let a = 10f64.to_radians();
        let off = 0.2f64.to_radians();
        // 1 s of rest, then the analytic decay (extremes exactly T_d/2 apart, ratio e^{−ζω0 T_d/2}).
        let rec = sampled(
            |t| {
                if t < 1.0 {
                    off
                } else {
                    off + a * (-zeta * w0 * (t - 1.0)).exp() * (wd * (t - 1.0)).cos()
                }
            },
            0.01,
            6000,
        );
        let fit = fit_decay(&rec, 1.0).unwrap();
        let td = 2.0 * PI / wd;
        assert!(
            (fit.period_model_s / td - 1.0).abs() < 0.005,
            "{}",
            fit.period_model_s
        );
        assert!((fit.natural_period_s / t0 - 1.0).abs() < 0.005);
        for z in &fit.zeta_vs_amplitude {
            assert!((z.zeta / zeta - 1.0).abs() < 0.005, "{z:?}");
        }
        assert!(fit.zeta_vs_amplitude.len() > 20);
        // Linear damping: the quadratic part vanishes, ζ1 = ζ.
        assert!((fit.zeta1 / zeta - 1.0).abs() < 0.005);
        assert!(fit.b2_per_inertia.abs() < 1e-3);
        assert!((fit.offset_deg - 0.2).abs() < 0.2);
    }

    /// Free decay of φ̈ + b1 φ̇ + b2 φ̇|φ̇| + ω0² φ = 0 (per unit inertia) from rest at 20°,
    /// RK4 with step `dt` (well below the period: the integration error is negligible).
    fn lin_quad_decay(w0: f64, b1: f64, b2: f64, dt: f64, n: usize) -> DecayRecord {
        let mut f = |_t: f64, y: &Vector2<f64>| {
            Vector2::new(y[1], -b1 * y[1] - b2 * y[1] * y[1].abs() - w0 * w0 * y[0])
        };
        let mut y = Vector2::new(20f64.to_radians(), 0.0);
        let mut rec = DecayRecord {
            time_s: vec![],
            phi_rad: vec![],
        };
        for k in 0..n {
            rec.time_s.push(k as f64 * dt);
            rec.phi_rad.push(y[0]);
            y = rk4_step(&mut f, k as f64 * dt, &y, dt);
        }
        rec
    }

    /// Tolerance of the recovered b1/I and b2/I: 5 %. The fit rests on equivalent
    /// linearisation (the quadratic term's energy per half cycle at the mean amplitude), exact
    /// only as the damping goes to zero; at ζ ≈ 0.01–0.04 its error is about 1 %.
    const B_TOLERANCE: f64 = 0.05;

    #[test]
    fn rk4_linear_quadratic_decay_recovers_b1_b2() {
        let w0 = 2.0 * PI / 2.5;
        let (b1, b2) = (2.0 * 0.01 * w0, 0.08);
        let rec = lin_quad_decay(w0, b1, b2, 0.005, 16_000);
        let fit = fit_decay(&rec, 1.0).unwrap();
        eprintln!(
            "b1 {} vs {b1}, b2 {} vs {b2}",
            fit.b1_per_inertia_1_s, fit.b2_per_inertia
        );
        assert!((fit.b1_per_inertia_1_s / b1 - 1.0).abs() < B_TOLERANCE);
        assert!((fit.b2_per_inertia / b2 - 1.0).abs() < B_TOLERANCE);
        assert!(fit.rejected_half_periods.is_empty() && fit.warnings.is_empty());
    }

    /// The same analytic decay with a disturbed end appended (the carriage stopping: the model
    /// is swung through three fast, strongly damped half-cycles and held; the last one never
    /// crosses back, so two disturbed half-periods reach the fit). Used whole, its short
    /// half-periods give large decrements at the smallest amplitudes, so ζ seems to fall with
    /// amplitude: b2 < 0 and ζ1 too high. The median rule rejects them and recovers b1, b2.
    #[test]
    fn a_spurious_tail_is_rejected_and_b1_b2_are_recovered() {
        let w0 = 2.0 * PI / 2.5;
        let (b1, b2) = (2.0 * 0.01 * w0, 0.08);
        let dt = 0.005;
        let mut rec = lin_quad_decay(w0, b1, b2, dt, 8_000);
        // Cut at the last extreme of the clean part (φ̇ changes sign there).
        let p = &rec.phi_rad;
        let cut = (1..p.len() - 1)
            .rev()
            .find(|&i| (p[i] - p[i - 1]) * (p[i + 1] - p[i]) <= 0.0)
            .unwrap();
        rec.time_s.truncate(cut + 1);
        rec.phi_rad.truncate(cut + 1);
        let (t_c, e_c) = (rec.time_s[cut], rec.phi_rad[cut]);
        assert!(e_c.abs().to_degrees() > 2.0, "{}", e_c.to_degrees());
        let half = 0.6 * PI / w0; // 60 % of the free half-period
        let decay_rate = 2f64.ln() / half; // amplitude halves every disturbed half-cycle
        for k in 1..=((3.0 * half + 5.0) / dt) as usize {
            let s = (k as f64 * dt).min(3.0 * half);
            rec.time_s.push(t_c + k as f64 * dt);
            rec.phi_rad
                .push(e_c * (-decay_rate * s).exp() * (PI * s / half).cos());
        }
        let whole = DecayOptions {
            max_half_period_deviation: 0.99,
            ..DecayOptions::default()
        };
        let bad = fit_decay_with(&rec, 1.0, &whole).unwrap();
        eprintln!(
            "whole record: ζ1 {} (true {}), b2 {}",
            bad.zeta1,
            b1 / (2.0 * w0),
            bad.b2_per_inertia
        );
        assert!(bad.b2_per_inertia < 0.0 && bad.zeta1 > 1.2 * b1 / (2.0 * w0));
        assert!(bad
            .warnings
            .iter()
            .any(|w| w.starts_with("unphysical fit: b2/I")));
        let fit = fit_decay(&rec, 1.0).unwrap();
        assert_eq!(
            fit.rejected_half_periods.len(),
            2,
            "{:?}",
            fit.rejected_half_periods
        );
        for r in &fit.rejected_half_periods {
            // (The refined extreme at the splice sits a few hundredths of a second early: its
            // parabola spans the kink.)
            assert!(
                r.from_s > t_c - 0.1 && (r.deviation + 0.4).abs() < 0.05,
                "{r:?}"
            );
        }
        assert!((fit.b1_per_inertia_1_s / b1 - 1.0).abs() < B_TOLERANCE);
        assert!((fit.b2_per_inertia / b2 - 1.0).abs() < B_TOLERANCE);
        let td = 2.0 * PI / w0;
        assert!((fit.period_model_s / td - 1.0).abs() < 0.01);
        assert!(fit.warnings.len() == 1 && fit.warnings[0].contains("not free decay"));
    }

    #[test]
    fn a_time_window_selects_the_free_part_and_must_lie_inside_the_record() {
        let w0 = 2.0 * PI / 2.5;
        let (b1, b2) = (2.0 * 0.01 * w0, 0.08);
        let rec = lin_quad_decay(w0, b1, b2, 0.005, 16_000);
        let opt = |from, to| DecayOptions {
            from_s: from,
            to_s: to,
            ..DecayOptions::default()
        };
        // The first 40 s alone recover the same damping (it is one law throughout).
        let fit = fit_decay_with(&rec, 1.0, &opt(None, Some(40.0))).unwrap();
        assert!(fit.window_s[1] <= 40.0 && fit.peaks.last().unwrap().time_s < 40.0);
        assert!((fit.b1_per_inertia_1_s / b1 - 1.0).abs() < B_TOLERANCE);
        assert!((fit.b2_per_inertia / b2 - 1.0).abs() < B_TOLERANCE);
        for (from, to) in [
            (Some(-1.0), None),
            (None, Some(100.0)),
            (Some(30.0), Some(20.0)),
        ] {
            assert!(matches!(
                fit_decay_with(&rec, 1.0, &opt(from, to)),
                Err(DecayError::BadWindow { .. })
            ));
        }
        // A window over two half-cycles: too few extremes.
        assert!(matches!(
            fit_decay_with(&rec, 1.0, &opt(Some(10.0), Some(12.6))),
            Err(DecayError::TooFewPeaks { .. })
        ));
    }

    #[test]
    fn few_cycles_are_warned() {
        let w0 = 2.0 * PI / 2.5;
        let rec = lin_quad_decay(w0, 2.0 * 0.01 * w0, 0.08, 0.005, 16_000);
        // Release at t = 0, skip one extreme, then five extremes: four half-periods, three
        // decrements.
        let fit = fit_decay_with(
            &rec,
            1.0,
            &DecayOptions {
                to_s: Some(7.6),
                ..DecayOptions::default()
            },
        )
        .unwrap();
        assert_eq!(fit.zeta_vs_amplitude.len(), 3, "{:?}", fit.peaks);
        assert!(fit.warnings.iter().any(|w| w.contains("too few cycles")));
    }

    #[test]
    fn kvlcc2_record() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/kvlcc2/model_test_21337.csv");
        let rec = read_decay_csv(&path, "time", "phi", AngleUnit::Rad).unwrap();
        let fit = fit_decay(&rec, 68.0).unwrap();
        let z0 = fit.zeta_vs_amplitude[0];
        eprintln!(
            "KVLCC2: T_d model {:.4} s, full {:.3} s, T0 full {:.3} s, ζ at {:.2}° = {:.5}, last {:?}, ζ1 {:.5}, b1/I {:.5} 1/s, b2/I {:.5}, peaks {}",
            fit.period_model_s, fit.period_s, fit.natural_period_s, z0.amplitude_deg, z0.zeta,
            fit.zeta_vs_amplitude.last().unwrap(), fit.zeta1, fit.b1_per_inertia_1_s, fit.b2_per_inertia, fit.peaks.len()
        );
        // From the record's own raw extremes (sample maxima, read independently of this code):
        // −9.56° at 24.92 s, +9.235° at 26.18 s, −8.975° at 27.44 s, … , −3.765° at 91.05 s:
        // 52 half periods in 66.13 s → T_d = 2.543 s model, 2.543·√68 = 20.97 s full scale.
        assert!((fit.period_model_s - 2.543).abs() < 0.01);
        assert!((fit.period_s - 20.97).abs() < 0.1);
        // Largest amplitudes: h = (9.235+8.975)/2 = 9.105, (8.975+8.75)/2 = 8.8625 →
        // δ = ln(9.105/8.8625) = 0.0270, ζ = δ/π ≈ 0.0086 at about 9.0°.
        assert!((z0.amplitude_deg - 9.0).abs() < 0.1);
        assert!((z0.zeta - 0.0086).abs() < 0.001);
        // Smallest amplitudes used (≈ 3.9°): h = (4.095+4.055)/2 = 4.075, (4.055+3.985)/2 = 4.02
        // → δ = 0.0136, ζ ≈ 0.0043: the damping is clearly amplitude dependent (quadratic part).
        let zl = fit.zeta_vs_amplitude.last().unwrap();
        assert!(zl.amplitude_deg < 4.2 && (zl.zeta - 0.0045).abs() < 0.001);
        // The clean record is free decay throughout: nothing rejected, b2 ≥ 0, no warning.
        // (The data set publishes no ζ to compare with; the decrements above are the check.)
        assert!(fit.b2_per_inertia > 0.0 && fit.zeta1 > 0.0);
        assert!(fit.rejected_half_periods.is_empty() && fit.warnings.is_empty());
        // Consistency with the run's particulars (full scale, run_21337_parameters.csv):
        // dry inertia alone, T = 2π kxx/√(g GM) = 2π·23.2/√(9.81·5.73) = 19.44 s; the measured
        // T0 ≈ 20.99 s implies added inertia a44/I_xx = (20.99/19.44)² − 1 ≈ 0.17, inside the
        // 0.10–0.25 range documented in roll.rs.
        let dry = 2.0 * PI * 23.2 / (9.81f64 * 5.73).sqrt();
        let added = (fit.natural_period_s / dry).powi(2) - 1.0;
        assert!((0.10..0.25).contains(&added), "{added}");
    }

    #[test]
    fn bad_files_are_reported_with_line_and_column() {
        let e = parse_decay_csv(
            "time,phi\n0,0.1\n0.1,abc\n",
            "x.csv",
            "time",
            "phi",
            AngleUnit::Rad,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("x.csv:3") && e.to_string().contains("abc"),
            "{e}"
        );
        // A non-finite value is named by line and column without echoing it.
        let e = parse_decay_csv(
            "time,phi\n0,0.1\n0.1,NaN\n",
            "x.csv",
            "time",
            "phi",
            AngleUnit::Rad,
        )
        .unwrap_err();
        assert!(matches!(e, DecayError::NotFinite { line: 3, .. }), "{e}");
        assert!(!e.to_string().to_lowercase().contains("nan"), "{e}");
        let e =
            parse_decay_csv("t,phi\n0,0.1\n", "x.csv", "time", "phi", AngleUnit::Rad).unwrap_err();
        assert!(matches!(e, DecayError::MissingColumn { .. }));
        assert!(e.to_string().contains("columns: t, phi"), "{e}");
        // the first line of a file of another kind is not echoed
        for other in [
            "name = \"secret hull\"\n",
            "secret words, more secret words\n",
        ] {
            let e = parse_decay_csv(other, "x.csv", "time", "phi", AngleUnit::Rad).unwrap_err();
            assert!(!e.to_string().contains("secret"), "{e}");
        }
        let e = parse_decay_csv(
            "time,phi\n0,0.1\n0,0.2\n",
            "x.csv",
            "time",
            "phi",
            AngleUnit::Rad,
        )
        .unwrap_err();
        assert!(matches!(e, DecayError::TimeNotIncreasing { line: 3, .. }));
        let flat = sampled(|_| 0.0, 0.1, 100);
        assert!(matches!(
            fit_decay(&flat, 1.0),
            Err(DecayError::TooFewPeaks { .. })
        ));
    }
}
