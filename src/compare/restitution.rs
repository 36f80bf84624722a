//! Realised restitution across engines: the binary-collision calibration of each
//! engine ([`crate::external::calibration`]) compared with the native engine's, per case and
//! material pair.
//!
//! Other engines' rows become cross-code reference entries ([`records`]): recorded ones live in
//! `reference/cross-code/`, and rows measured by this validation replace recorded entries with the
//! same id. [`verdicts`] compares each native row with every entry of the same case and pair under
//! the tolerance file's checks that select realised-restitution cross-code entries. A comparison
//! is gated only when both engines apply the same tensile-clipping convention to that case (the
//! slip rule does not act in a head-on collision); otherwise it is informational and says why.

use super::reference::{self, Kind, Match, Quantity, Reference, ReferenceSet, Scalar};
use super::tolerance::{Tolerance, ToleranceFile};
use super::{Coverage, Ctx, Evaluation, Verdict, add_detail, clipping_difference, convention_note, conventions};
use crate::case::Case;
use serde::Serialize;

/// Realised restitution of one engine for one material pair at one nominal ε_n.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RestitutionRow {
    /// Engine.
    pub engine: String,
    /// Case whose constants were used.
    pub case: String,
    /// Material pair (grain-grain, grain-wall, grain-projectile).
    pub pair: String,
    /// Nominal ε_n (dimensionless).
    pub nominal: f64,
    /// Realised ε_n (dimensionless).
    pub realised: f64,
    /// Where it was measured.
    pub source: String,
}

/// The id of the cross-code entry of `engine`'s realised restitution for `pair` in `case`.
pub fn record_id(engine: &str, case: &str, pair: &str) -> String {
    format!("xcode.{engine}.{case}.realised_restitution.{pair}")
}

/// Cross-code reference entries of the rows of engines other than native; `note` says when and
/// by which build they were measured.
pub fn records(rows: &[RestitutionRow], note: &str) -> Vec<Reference> {
    rows.iter()
        .filter(|r| r.engine != "native")
        .map(|r| Reference {
            pair: Some(r.pair.clone()),
            nominal: Some(r.nominal),
            note: note.into(),
            ..Reference::cross_code(
                record_id(&r.engine, &r.case, &r.pair),
                Quantity::RealisedRestitution,
                r.source.clone(),
                &r.case,
                r.realised,
                &r.engine,
            )
        })
        .collect()
}

fn case_of(r: &Reference) -> Option<&str> {
    match &r.setup.case {
        Some(Match::One(Scalar::Text(c))) => Some(c),
        _ => None,
    }
}

fn pair_of(r: &Reference) -> &str {
    r.pair.as_deref().unwrap_or("grain-grain")
}

/// The rows of every realised-restitution cross-code entry of `refs` (other engines).
pub fn recorded_rows(refs: &ReferenceSet) -> Vec<RestitutionRow> {
    refs.entries()
        .filter(|r| r.quantity == Quantity::RealisedRestitution && r.kind == Kind::CrossCode)
        .filter_map(|r| {
            let nominal = r.nominal.or(match &r.setup.eps_n {
                Some(Match::One(Scalar::Number(v))) => Some(*v),
                _ => None,
            })?;
            Some(RestitutionRow {
                engine: r.engine.clone().unwrap_or_else(|| r.kind.label().into()),
                case: case_of(r).unwrap_or_default().to_string(),
                pair: pair_of(r).to_string(),
                nominal,
                realised: r.value?,
                source: r.source.clone(),
            })
        })
        .collect()
}

/// Verdicts of every native row against the realised-restitution entries of other engines for
/// the same case and pair, under each check of `tol` that selects the entry and names the
/// `realised_restitution` quantity. `cases` supplies the
/// contact options that decide whether the two engines' conventions match.
pub fn verdicts(native: &[RestitutionRow], refs: &ReferenceSet, cases: &[Case], tol: &ToleranceFile) -> Vec<Verdict> {
    let mut out = Vec::new();
    for r in refs.entries().filter(|r| r.quantity == Quantity::RealisedRestitution && r.kind == Kind::CrossCode) {
        let (Some(case_name), Some(other), Some(rv)) = (case_of(r), r.engine.as_deref(), r.value) else { continue };
        let Some(n) = native.iter().find(|n| n.engine == "native" && n.case == case_name && n.pair == pair_of(r))
        else {
            continue;
        };
        let case = cases.iter().find(|c| c.name == case_name);
        // Only checks written for this quantity: a check without a quantity filter (e.g. the
        // depth-series bands) is about runs.
        for c in tol.checks.iter().filter(|c| c.selects(r) && c.quantities.contains(&Quantity::RealisedRestitution)) {
            let ctx = Ctx { r, c, fit: reference::Fit::Exact, engine: "native" };
            let mut v = ctx.verdict(vec![case_name.to_string()], Some(n.realised), format!("{:.5}", n.realised));
            v.name = format!("{} / {} [native vs {other}]", c.id, r.id);
            v.quantity = format!("realised restitution, {}", pair_of(r));
            let gap = n.realised - rv;
            v.gap = Some(gap);
            let allowed = match c.tolerance {
                Tolerance::Absolute { tol } => tol,
                Tolerance::Relative { tol } => tol * rv.abs(),
                _ => {
                    v.within = false;
                    add_detail(&mut v, "only absolute and relative tolerances apply to realised restitution");
                    out.push(v);
                    continue;
                }
            };
            v.within = gap.abs() <= allowed;
            if !v.within {
                v.excess = Some(gap.abs() - allowed);
            }
            add_detail(
                &mut v,
                &format!(
                    "nominal ε_n {}; native realises {:+.3} % of it, {other} {:+.3} %",
                    n.nominal,
                    (n.realised / n.nominal - 1.0) * 100.0,
                    (rv / n.nominal - 1.0) * 100.0
                ),
            );
            // Only tensile clipping acts in a head-on collision (the slip rule does not).
            match case.filter(|k| conventions(other, k).is_some()) {
                None => {
                    v.gated = false;
                    add_detail(&mut v, "the case or the engine's conventions are unknown here: informational");
                }
                Some(k) => {
                    if let Some(diff) = clipping_difference(other, "native", k) {
                        v.gated = false;
                        add_detail(&mut v, &convention_note(&diff));
                    }
                }
            }
            out.push(v);
        }
    }
    out
}

/// Adds the coverage rows of the realised-restitution entries of `refs`, given their verdicts.
pub fn cover(ev: &mut Evaluation, refs: &ReferenceSet, verdicts: &[Verdict]) {
    for r in refs.entries().filter(|r| r.quantity == Quantity::RealisedRestitution) {
        let n = verdicts.iter().filter(|v| v.reference_id == r.id).count();
        let status = if n > 0 {
            format!("compared with the native calibration ({n} verdicts)")
        } else {
            "no native calibration of this case and pair in this validation".to_string()
        };
        ev.coverage.push(Coverage { reference: r.id.clone(), kind: r.kind, verdicts: (n, 0), status });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compare::tolerance::parse_tolerances;

    fn row(engine: &str, case: &str, realised: f64) -> RestitutionRow {
        RestitutionRow {
            engine: engine.into(),
            case: case.into(),
            pair: "grain-wall".into(),
            nominal: 0.5,
            realised,
            source: "test".into(),
        }
    }

    fn tol() -> ToleranceFile {
        parse_tolerances(
            "version = 1\n[[check]]\nid = \"xcode.restitution\"\nkinds = [\"cross_code\"]\nquantities = [\"realised_restitution\"]\ntolerance = { type = \"relative\", tol = 0.01 }\ngate = true\nreason = \"test\"\n",
            std::path::Path::new("t.toml"),
        )
        .unwrap()
    }

    fn case(name: &str, clip: bool) -> Case {
        let mut c = Case::from_file(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/ci/cone90-ps2.toml"))
            .unwrap();
        c.name = name.into();
        c.options.clip_tensile = clip;
        c
    }

    fn refs(rows: &[RestitutionRow]) -> ReferenceSet {
        let mut s = ReferenceSet::default();
        s.add_entries("test", "test", records(rows, ""));
        s
    }

    #[test]
    fn matched_conventions_gate_and_a_gap_beyond_one_percent_fails() {
        let cases = [case("a", true)];
        let native = [row("native", "a", 0.5499)];
        let close = verdicts(&native, &refs(&[row("liggghts", "a", 0.5489)]), &cases, &tol());
        assert_eq!(close.len(), 1);
        assert!(close[0].gated && close[0].within, "{close:?}");
        let far = verdicts(&native, &refs(&[row("liggghts", "a", 0.5300)]), &cases, &tol());
        assert!(far[0].gated && !far[0].within, "3.8 % apart must fail: {far:?}");
    }

    #[test]
    fn clipping_mismatch_is_informational_and_named() {
        // Native without clipping; YADE always clips.
        let cases = [case("a", false)];
        let v = verdicts(&[row("native", "a", 0.5034)], &refs(&[row("yade", "a", 0.5489)]), &cases, &tol());
        assert_eq!(v.len(), 1);
        assert!(!v[0].gated && !v[0].within);
        assert!(v[0].detail.contains("tensile clipping: native off, yade on"), "{}", v[0].detail);
    }

    #[test]
    fn records_round_trip_to_rows() {
        let rows = [row("yade", "a", 0.54892)];
        let back = recorded_rows(&refs(&rows));
        assert_eq!(back, rows.to_vec());
    }
}
