//! A table of the booklet: an id, a caption, columns with their units, and cells rounded as a
//! stability booklet rounds them (levers 0.001 m, angles 0.1°, areas 0.0001 m·rad). The HTML
//! sections render it (`templates/sections/table.html`) and `report --csv DIR` writes it, one
//! CSV per table, with the units in the header row (`heel_deg,gz_m`). The JSON keeps full
//! precision.

use super::view::f;

/// One table of the report.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// The HTML id, and the CSV file name (`<id>.csv`).
    pub id: String,
    pub caption: String,
    /// Header cells as printed, units in brackets ("GZ [m]").
    pub head: Vec<String>,
    /// CSV header keys with the unit in the name (`gz_m`); empty: the table has no CSV.
    pub keys: Vec<String>,
    pub rows: Vec<Row>,
    /// Totals line under the rows, e.g. "C1 = Σ Wᵢ·Cᵢ = 0.0000".
    pub total: String,
    /// Extra CSS class of the table (`compact`: small print, for the long tables).
    pub class: &'static str,
}

#[derive(Debug, Clone, Default)]
pub struct Row {
    pub cells: Vec<String>,
    /// CSS class of the last (verdict) cell.
    pub class: &'static str,
}

/// A column: its printed label, unit (`""` for none) and CSV key.
#[derive(Debug, Clone, Copy)]
pub struct Col {
    pub label: &'static str,
    pub unit: &'static str,
    pub key: &'static str,
}

/// Shorthand for a [`Col`].
pub const fn col(label: &'static str, unit: &'static str, key: &'static str) -> Col {
    Col { label, unit, key }
}

impl Table {
    /// An empty table with these columns, printed in small type (`compact`).
    pub fn new(id: impl Into<String>, caption: impl Into<String>, cols: &[Col]) -> Self {
        Self {
            id: id.into(),
            caption: caption.into(),
            head: cols
                .iter()
                .map(|c| match c.unit {
                    "" => c.label.to_string(),
                    u => format!("{} [{u}]", c.label),
                })
                .collect(),
            keys: cols.iter().map(|c| c.key.to_string()).collect(),
            class: "compact",
            ..Default::default()
        }
    }

    /// Appends a row of cells (one per column).
    pub fn push(&mut self, cells: Vec<String>) {
        debug_assert_eq!(cells.len(), self.head.len(), "table {}", self.id);
        self.rows.push(Row { cells, class: "" });
    }

    /// Appends a row whose last cell carries a verdict class.
    pub fn push_with(&mut self, cells: Vec<String>, class: &'static str) {
        self.rows.push(Row { cells, class });
    }

    /// The table with rows and columns swapped (the first column becomes the header row), for
    /// printing a long narrow table across the page; it has no CSV form of its own.
    pub fn transposed(&self) -> Table {
        let cols = self.head.len();
        let mut head = vec![self.head.first().cloned().unwrap_or_default()];
        head.extend(
            self.rows
                .iter()
                .map(|r| r.cells.first().cloned().unwrap_or_default()),
        );
        let rows = (1..cols)
            .map(|j| Row {
                cells: std::iter::once(self.head[j].clone())
                    .chain(
                        self.rows
                            .iter()
                            .map(|r| r.cells.get(j).cloned().unwrap_or_default()),
                    )
                    .collect(),
                class: "",
            })
            .collect();
        Table {
            id: self.id.clone(),
            caption: self.caption.clone(),
            head,
            keys: vec![],
            rows,
            total: self.total.clone(),
            class: self.class,
        }
    }

    /// The table as CSV (header row of keys with units, then the rounded cells); `None` when
    /// the table has no CSV keys.
    pub fn csv(&self) -> Option<Result<Vec<u8>, csv::Error>> {
        if self.keys.is_empty() {
            return None;
        }
        let write = || -> Result<Vec<u8>, csv::Error> {
            let mut w = csv::Writer::from_writer(vec![]);
            w.write_record(&self.keys)?;
            for r in &self.rows {
                // a dash (not computed) is an empty field in CSV
                w.write_record(
                    r.cells
                        .iter()
                        .map(|c| if c == "—" { "" } else { c.as_str() }),
                )?;
            }
            w.flush()?;
            w.into_inner().map_err(|e| csv::Error::from(e.into_error()))
        };
        Some(write())
    }
}

/// A lever or length to the millimetre (0.001 m).
pub fn m3(v: f64) -> String {
    f(Some(v), 3)
}

/// An angle to 0.1°.
pub fn deg1(v: f64) -> String {
    f(Some(v), 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_has_the_keys_then_the_rounded_cells() {
        let mut t = Table::new(
            "gz",
            "GZ",
            &[col("heel", "deg", "heel_deg"), col("GZ", "m", "gz_m")],
        );
        t.push(vec![deg1(10.04), m3(0.18409)]);
        t.push(vec![deg1(20.0), "—".into()]);
        assert_eq!(t.head, ["heel [deg]", "GZ [m]"]);
        let s = String::from_utf8(t.csv().unwrap().unwrap()).unwrap();
        assert_eq!(s, "heel_deg,gz_m\n10.0,0.184\n20.0,\n");
        assert!(Table::default().csv().is_none());
        let w = t.transposed();
        assert_eq!(w.head, ["heel [deg]", "10.0", "20.0"]);
        assert_eq!(w.rows[0].cells, ["GZ [m]", "0.184", "—"]);
        assert!(w.csv().is_none());
    }
}
