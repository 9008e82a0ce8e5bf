//! The rule for every report the core hands out: each number in it is finite. JSON has no NaN or infinity
//! (serde_json writes them as null), so a report that broke the rule would reach a reader as a missing value; the
//! core returns an error naming the first such field instead.

use serde::Serialize;
use serde_json::Value;

/// `Ok` when every number in `report`'s JSON is finite, else an error naming the field (`what.field[index]...`).
pub fn ensure_finite<T: Serialize>(what: &str, report: &T) -> Result<(), String> {
    let value = serde_json::to_value(report).map_err(|e| format!("{what}: {e}"))?;
    walk(&value, what)
}

fn walk(v: &Value, path: &str) -> Result<(), String> {
    match v {
        Value::Null => Err(format!("{path} is not a finite number: the computation overflowed")),
        Value::Array(a) => a.iter().enumerate().try_for_each(|(i, x)| walk(x, &format!("{path}[{i}]"))),
        Value::Object(o) => o.iter().try_for_each(|(k, x)| walk(x, &format!("{path}.{k}"))),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Report {
        objective: f64,
        samples: Vec<[f64; 2]>,
    }

    #[test]
    fn a_non_finite_number_is_named_by_its_field() {
        let ok = Report { objective: 1.0, samples: vec![[0.0, 2.0]] };
        assert!(ensure_finite("eval", &ok).is_ok());
        let bad = Report { objective: 1.0, samples: vec![[0.0, 2.0], [f64::INFINITY, 0.0]] };
        assert_eq!(
            ensure_finite("eval", &bad).unwrap_err(),
            "eval.samples[1][0] is not a finite number: the computation overflowed"
        );
        let nan = Report { objective: f64::NAN, samples: vec![] };
        assert!(ensure_finite("eval", &nan).unwrap_err().starts_with("eval.objective"));
    }
}
