//! The results table of a study: one row per point, as JSON (serde) and as CSV.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::values_json;
use crate::entry_3dof::report::EntryResult;
use crate::result::SolveResult;
use crate::status::JobStatus;
use crate::study::Start;

/// One row of a study's results table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointRow {
    pub index: u32,
    /// Swept path -> value, in the sweep's order.
    pub values: Value,
    pub job_id: Option<String>,
    pub status: JobStatus,
    pub iterations: Option<u32>,
    pub mass_kg: Option<f64>,
    /// An `entry_3dof` point's objective value (in its result's
    /// `objective_unit`); absent for planar points, whose objective is
    /// `mass_kg`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objective_value: Option<f64>,
    pub max_q_pa: Option<f64>,
    pub design: Option<DesignRow>,
    pub wall_s: Option<f64>,
    /// Threshold studies: how the point started (`guess` or `warm`). A
    /// retried chained point: which of its two attempts the row reports.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start: Option<Start>,
    /// A chained point that did not converge from its predecessor's answer:
    /// the job of its retry from the guess (the service's runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub retry_job_id: Option<String>,
    /// Every job the point ran, in order (a retried chained point: its warm
    /// attempt, then its retry); `wall_s` is the sum of their wall times.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub attempt_job_ids: Vec<String>,
}

/// The design values of a row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignRow {
    pub cone_half_angle_deg: Option<f64>,
    pub parachute_diameter_m: Option<f64>,
    pub switch_time_s: Option<f64>,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl PointRow {
    /// A row from a finished solve.
    pub fn from_result(
        index: u32,
        values: &[(String, f64)],
        r: &SolveResult,
        wall_s: f64,
        job_id: Option<String>,
    ) -> PointRow {
        PointRow {
            index,
            values: values_json(values),
            job_id,
            status: r.status.into(),
            iterations: Some(r.iterations),
            mass_kg: finite(r.mass_kg.total),
            objective_value: None,
            max_q_pa: finite(r.max_q_pa),
            design: Some(DesignRow {
                cone_half_angle_deg: finite(r.design.cone_half_angle_deg),
                parachute_diameter_m: r.design.parachute_diameter_m.and_then(finite),
                switch_time_s: r.design.switch_time_s.and_then(finite),
            }),
            wall_s: Some(wall_s),
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    /// A row from a finished `entry_3dof` solve: its objective value,
    /// no mass or design.
    pub fn from_entry_result(
        index: u32,
        values: &[(String, f64)],
        r: &EntryResult,
        wall_s: f64,
        job_id: Option<String>,
    ) -> PointRow {
        PointRow {
            index,
            values: values_json(values),
            job_id,
            status: r.status.into(),
            iterations: Some(r.iterations),
            mass_kg: None,
            objective_value: r.objective_value.and_then(finite),
            max_q_pa: r.max_q_pa.and_then(finite),
            design: None,
            wall_s: Some(wall_s),
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    /// The row of a point that could not be run.
    pub fn failed(index: u32, values: &[(String, f64)]) -> PointRow {
        PointRow {
            index,
            values: values_json(values),
            job_id: None,
            status: JobStatus::Failed,
            iterations: None,
            mass_kg: None,
            objective_value: None,
            max_q_pa: None,
            design: None,
            wall_s: None,
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    /// The value of a swept path in this row.
    pub fn value(&self, path: &str) -> Option<f64> {
        self.values.get(path).and_then(Value::as_f64)
    }
}

/// A column of the CSV table after the swept values: its name and its cell
/// of a row (empty where it does not apply). The header and the rows both
/// come from [`COLUMNS`], so they cannot drift apart.
struct Column {
    name: &'static str,
    cell: fn(&PointRow) -> String,
}

fn cell(v: Option<f64>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

fn design_cell(r: &PointRow, field: fn(&DesignRow) -> Option<f64>) -> String {
    cell(r.design.as_ref().and_then(field))
}

/// The CSV columns after `index` and the swept paths, in order; the names
/// are those of the JSON row's fields (`design` flattened).
static COLUMNS: [Column; 12] = [
    Column {
        name: "status",
        cell: |r| r.status.to_string(),
    },
    Column {
        name: "mass_kg",
        cell: |r| cell(r.mass_kg),
    },
    Column {
        name: "cone_half_angle_deg",
        cell: |r| design_cell(r, |d| d.cone_half_angle_deg),
    },
    Column {
        name: "parachute_diameter_m",
        cell: |r| design_cell(r, |d| d.parachute_diameter_m),
    },
    Column {
        name: "switch_time_s",
        cell: |r| design_cell(r, |d| d.switch_time_s),
    },
    Column {
        name: "max_q_pa",
        cell: |r| cell(r.max_q_pa),
    },
    Column {
        name: "iterations",
        cell: |r| r.iterations.map(|i| i.to_string()).unwrap_or_default(),
    },
    Column {
        name: "wall_s",
        cell: |r| cell(r.wall_s),
    },
    Column {
        name: "job_id",
        cell: |r| r.job_id.clone().unwrap_or_default(),
    },
    Column {
        name: "start",
        cell: |r| r.start.map_or("", Start::as_str).to_string(),
    },
    Column {
        name: "retry_job_id",
        cell: |r| r.retry_job_id.clone().unwrap_or_default(),
    },
    Column {
        name: "attempt_job_ids",
        cell: |r| r.attempt_job_ids.join(";"),
    },
];

/// The results table as CSV (header first): `index`, one column per swept
/// path, then [`COLUMNS`]: `status`, `mass_kg`, the design, `max_q_pa`,
/// `iterations`, `wall_s`, `job_id`, `start`, `retry_job_id` and
/// `attempt_job_ids` (`;`-separated).
///
/// The rows of an `entry_3dof` study (any row with an `objective_value`)
/// have no mass or design: their columns are `status`, `objective_value`,
/// then those from `max_q_pa` on.
pub fn results_csv(paths: &[String], rows: &[PointRow]) -> String {
    let columns: Vec<&Column> = if rows.iter().any(|r| r.objective_value.is_some()) {
        std::iter::once(&COLUMNS[0])
            .chain(std::iter::once(&OBJECTIVE_COLUMN))
            .chain(COLUMNS.iter().skip_while(|c| c.name != "max_q_pa"))
            .collect()
    } else {
        COLUMNS.iter().collect()
    };
    let header = std::iter::once("index".to_string())
        .chain(paths.iter().cloned())
        .chain(columns.iter().map(|c| c.name.to_string()));
    let mut lines = vec![header.collect::<Vec<_>>().join(",")];
    for r in rows {
        let line = std::iter::once(r.index.to_string())
            .chain(paths.iter().map(|p| cell(r.value(p))))
            .chain(columns.iter().map(|c| (c.cell)(r)));
        lines.push(line.collect::<Vec<_>>().join(","));
    }
    lines.push(String::new());
    lines.join("\n")
}

/// The column of an `entry_3dof` row's objective value.
static OBJECTIVE_COLUMN: Column = Column {
    name: "objective_value",
    cell: |r| cell(r.objective_value),
};

/// The results as a fixed-width text table (the CLI's output).
pub fn results_table(paths: &[String], rows: &[PointRow]) -> String {
    use std::fmt::Write;
    let opt = |v: Option<f64>, d: usize| v.map_or("—".to_string(), |x| format!("{x:.d$}"));
    let mut out = String::new();
    if rows.iter().any(|r| r.objective_value.is_some()) {
        let _ = write!(out, "{:>5}", "index");
        for p in paths {
            let _ = write!(out, " {:>32}", p);
        }
        let _ = writeln!(
            out,
            " {:>12} {:>16} {:>10} {:>6} {:>8} {:>6}",
            "status", "objective_value", "max_q_pa", "iters", "wall_s", "start"
        );
        for r in rows {
            let _ = write!(out, "{:>5}", r.index);
            for p in paths {
                let _ = write!(out, " {:>32}", opt(r.value(p), 4));
            }
            let _ = writeln!(
                out,
                " {:>12} {:>16} {:>10} {:>6} {:>8} {:>6}",
                r.status,
                opt(r.objective_value, 4),
                opt(r.max_q_pa, 1),
                r.iterations.map_or("—".into(), |i| i.to_string()),
                opt(r.wall_s, 1),
                r.start.map_or("", Start::as_str)
            );
        }
        return out;
    }
    let _ = write!(out, "{:>5}", "index");
    for p in paths {
        let _ = write!(out, " {:>24}", p);
    }
    let _ = writeln!(
        out,
        " {:>12} {:>10} {:>8} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6}",
        "status", "mass_kg", "delta_c", "D0_m", "t_s1_s", "max_q_pa", "iters", "wall_s", "start"
    );
    for r in rows {
        let _ = write!(out, "{:>5}", r.index);
        for p in paths {
            let _ = write!(out, " {:>24}", opt(r.value(p), 4));
        }
        let d = r.design;
        let _ = writeln!(
            out,
            " {:>12} {:>10} {:>8} {:>7} {:>8} {:>9} {:>6} {:>8} {:>6}",
            r.status,
            opt(r.mass_kg, 2),
            opt(d.and_then(|d| d.cone_half_angle_deg), 3),
            opt(d.and_then(|d| d.parachute_diameter_m), 2),
            opt(d.and_then(|d| d.switch_time_s), 2),
            opt(r.max_q_pa, 1),
            r.iterations.map_or("—".into(), |i| i.to_string()),
            opt(r.wall_s, 1),
            r.start.map_or("", Start::as_str)
        );
    }
    out
}

/// Point counts by status.
pub fn counts(rows: &[PointRow]) -> Value {
    let mut m = Map::new();
    for r in rows {
        let key = r.status.as_str();
        let n = m.get(key).and_then(Value::as_u64).unwrap_or(0);
        m.insert(key.to_string(), Value::from(n + 1));
    }
    Value::Object(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn results_csv_has_one_column_per_path() {
        let rows = vec![PointRow {
            index: 0,
            values: json!({"constraints.q_max_pa": 1000, "wind.scale": 0.5}),
            job_id: Some("j".into()),
            status: JobStatus::Converged,
            iterations: Some(41),
            mass_kg: Some(3088.2),
            objective_value: None,
            max_q_pa: Some(999.0),
            design: Some(DesignRow {
                cone_half_angle_deg: Some(19.2),
                parachute_diameter_m: Some(13.8),
                switch_time_s: Some(-33.3),
            }),
            wall_s: Some(1.5),
            start: Some(Start::Guess),
            retry_job_id: Some("j".into()),
            attempt_job_ids: vec!["w".into(), "j".into()],
        }];
        let paths = vec!["constraints.q_max_pa".to_string(), "wind.scale".to_string()];
        let csv = results_csv(&paths, &rows);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "index,constraints.q_max_pa,wind.scale,status,mass_kg,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,iterations,wall_s,job_id,start,retry_job_id,attempt_job_ids"
        );
        assert_eq!(
            lines[1],
            "0,1000,0.5,converged,3088.2,19.2,13.8,-33.3,999,41,1.5,j,guess,j,w;j"
        );
        assert_eq!(counts(&rows), json!({"converged": 1}));
    }

    #[test]
    fn the_csv_columns_are_the_json_fields() {
        let row = PointRow {
            index: 3,
            values: json!({"wind.scale": 0.5}),
            job_id: Some("j".into()),
            status: JobStatus::Stalled,
            iterations: Some(7),
            mass_kg: Some(1.0),
            objective_value: None,
            max_q_pa: Some(2.0),
            design: Some(DesignRow {
                cone_half_angle_deg: Some(3.0),
                parachute_diameter_m: Some(4.0),
                switch_time_s: Some(5.0),
            }),
            wall_s: Some(6.0),
            start: Some(Start::Warm),
            retry_job_id: Some("r".into()),
            attempt_job_ids: vec!["w".into(), "r".into()],
        };
        let json = serde_json::to_value(&row).unwrap();
        let mut fields: Vec<String> = Vec::new();
        for (k, v) in json.as_object().unwrap() {
            match k.as_str() {
                "index" | "values" => {}
                "design" => fields.extend(v.as_object().unwrap().keys().cloned()),
                _ => fields.push(k.clone()),
            }
        }
        let mut columns: Vec<String> = COLUMNS.iter().map(|c| c.name.to_string()).collect();
        fields.sort();
        columns.sort();
        assert_eq!(columns, fields);
        // An empty row leaves every optional cell empty.
        let csv = results_csv(&["wind.scale".into()], &[PointRow::failed(0, &[])]);
        assert_eq!(csv.lines().nth(1), Some("0,,failed,,,,,,,,,,,"));
    }

    #[test]
    fn an_entry_3dof_table_has_the_objective_and_no_mass_or_design() {
        let row = PointRow {
            objective_value: Some(34.1),
            mass_kg: None,
            design: None,
            ..PointRow::failed(1, &[("terminal.latitude_deg.value".into(), 20.0)])
        };
        let row = PointRow {
            status: JobStatus::Converged,
            ..row
        };
        let paths = ["terminal.latitude_deg.value".to_string()];
        let csv = results_csv(&paths, std::slice::from_ref(&row));
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "index,terminal.latitude_deg.value,status,objective_value,max_q_pa,iterations,wall_s,job_id,start,retry_job_id,attempt_job_ids"
        );
        assert_eq!(lines[1], "1,20,converged,34.1,,,,,,,");
        let table = results_table(&paths, &[row]);
        assert!(
            table.contains("objective_value") && table.contains("34.1000"),
            "{table}"
        );
        assert!(!table.contains("mass_kg"), "{table}");
    }
}
