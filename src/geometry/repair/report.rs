//! The list of every change a repair made, with its location and the volume it changed
//! (about the report's reference point), as text and JSON.

use std::fmt;

use serde::Serialize;

use crate::geometry::error::Xyz;

/// Two vertices welded into one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeldFix {
    /// The vertex removed (input numbering) …
    pub vertex: u32,
    /// … replaced by this one, which keeps its position.
    pub into: u32,
    pub at: Xyz,
    pub distance_m: f64,
}

/// A degenerate triangle removed (and, for a sliver, the triangle across its long edge split
/// at the sliver's middle corner, so that the surface stays closed).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DegenerateFix {
    /// Input number of the triangle removed (`None`: one made by an earlier step).
    pub triangle: Option<usize>,
    pub corners: [Xyz; 3],
    pub area_m2: f64,
    /// The triangle across a sliver's long edge was split at the sliver's middle corner …
    pub neighbour_split: bool,
    /// … this one (input number; `None` if made by the repair or not split).
    pub split_neighbour: Option<usize>,
    pub volume_change_m3: f64,
}

/// Copies of one triangle (the same three vertices) removed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DuplicateFix {
    /// Input numbers of the copies removed.
    pub removed: Vec<Option<usize>>,
    /// The copy kept (`None` when all were removed: a double sheet of opposite copies).
    pub kept: Option<usize>,
    pub corners: [Xyz; 3],
    pub volume_change_m3: f64,
}

/// A hole closed by ear clipping of its boundary (no vertex added).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HoleFix {
    pub edges: usize,
    /// The boundary's corners in order.
    pub boundary: Vec<Xyz>,
    pub perimeter_m: f64,
    pub area_m2: f64,
    /// Largest distance of a boundary corner from the hole's mean plane, m.
    pub off_plane_m: f64,
    pub triangles_added: usize,
    pub volume_change_m3: f64,
}

/// A pinched vertex (its triangles form several fans that touch only there) split into one
/// vertex per fan at the same position; no volume change.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PinchFix {
    pub vertex: u32,
    pub at: Xyz,
    pub fans: usize,
}

/// Triangles of one connected surface turned over so that all are oriented alike and outward.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlipFix {
    /// Input numbers of the triangles turned (`None`: made by an earlier step).
    pub triangles: Vec<Option<usize>>,
    /// Corners of the first of them.
    pub first_corners: [Xyz; 3],
    /// The surface was consistent but inward: every triangle of it was turned.
    pub whole_surface: bool,
    pub volume_change_m3: f64,
}

/// What a repair did, step by step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RepairReport {
    pub weld_tolerance_m: f64,
    /// The tolerance was the default (a fraction of the bounding-box diagonal).
    pub weld_tolerance_is_default: bool,
    pub max_hole_edges: usize,
    /// Volumes are summed about this point (the input's bounding-box centre).
    pub reference_point: Xyz,
    /// The input's signed volume about the reference point (its volume only if it was
    /// closed), m³.
    pub volume_before_m3: f64,
    pub volume_after_m3: f64,
    pub welds: Vec<WeldFix>,
    /// The volume change of all welds together (welded vertices move), m³.
    pub weld_volume_change_m3: f64,
    pub degenerate: Vec<DegenerateFix>,
    pub duplicates: Vec<DuplicateFix>,
    pub holes: Vec<HoleFix>,
    pub pinches: Vec<PinchFix>,
    pub flips: Vec<FlipFix>,
}

impl RepairReport {
    /// Number of changes listed.
    pub fn change_count(&self) -> usize {
        self.welds.len()
            + self.degenerate.len()
            + self.duplicates.len()
            + self.holes.len()
            + self.pinches.len()
            + self.flips.len()
    }
}

/// Lines of one step: at most this many listed in text (JSON lists all).
const TEXT_LIMIT: usize = 20;

fn index(i: Option<usize>) -> String {
    i.map_or("(new)".into(), |i| i.to_string())
}

fn list<T>(
    f: &mut fmt::Formatter<'_>,
    title: &str,
    items: &[T],
    line: impl Fn(&T) -> String,
) -> fmt::Result {
    if items.is_empty() {
        return Ok(());
    }
    writeln!(f, "  {title}: {}", items.len())?;
    for it in items.iter().take(TEXT_LIMIT) {
        writeln!(f, "    {}", line(it))?;
    }
    if items.len() > TEXT_LIMIT {
        writeln!(
            f,
            "    … and {} more (--json lists every one)",
            items.len() - TEXT_LIMIT
        )?;
    }
    Ok(())
}

impl fmt::Display for RepairReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "Mesh repair")?;
        writeln!(
            f,
            "  weld tolerance {:.3e} m{}, holes of at most {} edges filled",
            self.weld_tolerance_m,
            if self.weld_tolerance_is_default {
                " (default: 1e-6 × the bounding-box diagonal)"
            } else {
                ""
            },
            self.max_hole_edges
        )?;
        writeln!(
            f,
            "  volumes about {} (the input's bounding-box centre): before {:.6} m³, after \
             {:.6} m³ (change {:+.3e} m³)",
            self.reference_point,
            self.volume_before_m3,
            self.volume_after_m3,
            self.volume_after_m3 - self.volume_before_m3
        )?;
        writeln!(
            f,
            "  triangles are numbered from 0 in the input's order, \"(new)\" if the repair made \
             them; vertices likewise"
        )?;
        if self.change_count() == 0 {
            return writeln!(f, "  no change needed");
        }
        if !self.welds.is_empty() {
            writeln!(
                f,
                "  the welds together changed the volume by {:+.3e} m³",
                self.weld_volume_change_m3
            )?;
        }
        list(f, "vertices welded", &self.welds, |w| {
            format!(
                "vertex {} at {} into vertex {} ({:.3e} m away)",
                w.vertex, w.at, w.into, w.distance_m
            )
        })?;
        list(f, "degenerate triangles removed", &self.degenerate, |d| {
            let split = if d.neighbour_split {
                format!(
                    ", triangle {} across its long edge split at its middle corner",
                    index(d.split_neighbour)
                )
            } else {
                String::new()
            };
            format!(
                "triangle {} {} – {} – {} (area {:.3e} m²){split}; volume {:+.3e} m³",
                index(d.triangle),
                d.corners[0],
                d.corners[1],
                d.corners[2],
                d.area_m2,
                d.volume_change_m3
            )
        })?;
        list(f, "duplicate triangles removed", &self.duplicates, |d| {
            let removed: Vec<String> = d.removed.iter().map(|&i| index(i)).collect();
            let kept = d.kept.map_or("none kept (opposite copies)".into(), |k| {
                format!("kept {k}")
            });
            format!(
                "triangle(s) {} at {} – {} – {}, {kept}; volume {:+.3e} m³",
                removed.join(", "),
                d.corners[0],
                d.corners[1],
                d.corners[2],
                d.volume_change_m3
            )
        })?;
        list(f, "holes filled", &self.holes, |h| {
            format!(
                "{} edges from {} (perimeter {:.4} m, area {:.4e} m², {:.2e} m off plane): {} \
                 triangle(s) added; volume {:+.6e} m³",
                h.edges,
                h.boundary[0],
                h.perimeter_m,
                h.area_m2,
                h.off_plane_m,
                h.triangles_added,
                h.volume_change_m3
            )
        })?;
        list(f, "pinched vertices split", &self.pinches, |p| {
            format!(
                "vertex {} at {} into {} (one per fan); volume unchanged",
                p.vertex, p.at, p.fans
            )
        })?;
        list(f, "surfaces re-oriented", &self.flips, |s| {
            let shown: Vec<String> = s.triangles.iter().take(8).map(|&i| index(i)).collect();
            format!(
                "{} triangle(s) turned over{} ({}{}; first {} – {} – {}); volume {:+.6e} m³",
                s.triangles.len(),
                if s.whole_surface {
                    ": the whole surface pointed inward"
                } else {
                    ""
                },
                shown.join(", "),
                if s.triangles.len() > 8 { ", …" } else { "" },
                s.first_corners[0],
                s.first_corners[1],
                s.first_corners[2],
                s.volume_change_m3
            )
        })
    }
}
