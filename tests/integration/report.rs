//! The HTML report's layout, built from verdicts without running anything: the summary matrix
//! (one row per case, one column per check family, each cell coloured by its worst verdict), the
//! figures after it, then the verdicts grouped by check with each reason given once and every
//! number of every verdict kept. Verdicts come from the committed CI report's verdicts.json and
//! from a few synthetic ones (a failed gate, a verdict over several cases, one with no case).

use super::common::root;
use ejecta::compare::reference::{Fit, ReferenceSet};
use ejecta::compare::{Category, Evaluation, Verdict};
use ejecta::report::ReportInput;
use ejecta::report::html::{esc, family, page};
use ejecta::report::plots::Figure;

/// The verdicts of the committed CI report (reports/ci/verdicts.json).
fn ci_verdicts() -> Vec<Verdict> {
    let text = std::fs::read_to_string(root().join("reports/ci/verdicts.json")).expect("the committed CI verdicts");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let s = |x: &serde_json::Value, k: &str| x[k].as_str().unwrap_or_else(|| panic!("{k}: {x}")).to_string();
    v["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| Verdict {
            name: s(x, "name"),
            check: s(x, "check"),
            category: match x["category"].as_str().unwrap() {
                "invariant" => Category::Invariant,
                "paper" => Category::Paper,
                "cross_code" => Category::CrossCode,
                c => panic!("category {c}"),
            },
            engine: s(x, "engine"),
            cases: x["cases"].as_array().unwrap().iter().map(|c| c.as_str().unwrap().to_string()).collect(),
            quantity: s(x, "quantity"),
            unit: s(x, "unit"),
            measured: x["measured"].as_f64(),
            measured_text: s(x, "measured_text"),
            reference: x["reference"].as_f64(),
            reference_text: s(x, "reference_text"),
            reference_id: s(x, "reference_id"),
            source: s(x, "source"),
            gap: x["gap"].as_f64(),
            tolerance: s(x, "tolerance"),
            // A verdicts.json written before the field existed says so only in the tolerance's words.
            statistical: x["statistical"].as_bool().unwrap_or_else(|| s(x, "tolerance").starts_with("p ≥")),
            within: x["within"].as_bool().unwrap(),
            gated: x["gated"].as_bool().unwrap(),
            fit: match x["fit"].as_str().unwrap() {
                "exact" => Fit::Exact,
                "analogue" => Fit::Analogue,
                "none" => Fit::None,
                f => panic!("fit {f}"),
            },
            excess: x["excess"].as_f64(),
            detail: s(x, "detail"),
            reason: s(x, "reason"),
        })
        .collect()
}

/// A verdict of `check` over `cases`.
fn verdict(check: &str, cases: &[&str], gated: bool, within: bool, measured: f64, reason: &str) -> Verdict {
    Verdict {
        name: format!("{check} / {} [native]", cases.join(", ")),
        check: check.into(),
        category: Category::Invariant,
        engine: "native".into(),
        cases: cases.iter().map(|c| c.to_string()).collect(),
        quantity: "a quantity".into(),
        unit: "g".into(),
        measured: Some(measured),
        measured_text: format!("{measured:.4} g"),
        reference: Some(1.0),
        reference_text: "1.0000 g".into(),
        reference_id: String::new(),
        source: "physics / sanity bound (reference/tolerances.toml)".into(),
        gap: Some(measured - 1.0),
        tolerance: "≤ 0.5 g".into(),
        statistical: false,
        within,
        gated,
        fit: Fit::None,
        excess: (!within).then_some((measured - 1.0).abs() - 0.5),
        detail: String::new(),
        reason: reason.into(),
    }
}

/// A report of the evaluation `ev` without runs.
fn input_of<'a>(ev: &'a Evaluation, refs: &'a ReferenceSet) -> ReportInput<'a> {
    ReportInput {
        suite: "test".into(),
        description: "synthetic verdicts".into(),
        command: "test".into(),
        engines: vec!["native".into()],
        runs: &[],
        evaluation: ev,
        references: refs,
        tolerances_path: "reference/tolerances.toml".into(),
        notes: vec!["a note".into()],
        restitution: Vec::new(),
        wall_time_s: 1.0,
        generated_utc: "2025-01-01T00:00:00Z".into(),
        pending: Vec::new(),
    }
}

/// The page of these verdicts (no runs, no references) with two figures.
fn html_of(verdicts: Vec<Verdict>) -> String {
    let ev = Evaluation { verdicts, coverage: Vec::new() };
    let refs = ReferenceSet::default();
    let inp = input_of(&ev, &refs);
    let fig = |stem: &str| Figure {
        stem: stem.into(),
        title: format!("figure {stem}"),
        caption: "caption".into(),
        size: (800, 500),
        has_data: true,
    };
    page(&inp, &[fig("fig-a"), fig("fig-b")])
}

/// The summary matrix's HTML.
fn matrix(html: &str) -> &str {
    let start = html.find("<table class=\"matrix\">").expect("the summary matrix");
    let end = start + html[start..].find("</table>").unwrap();
    &html[start..end]
}

/// Items in order of first appearance, without repeats.
fn distinct<'a>(items: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for i in items {
        if !out.contains(&i) {
            out.push(i);
        }
    }
    out
}

#[test]
fn summary_matrix_has_one_row_per_case_and_one_column_per_family() {
    let vs = ci_verdicts();
    let cases = distinct(vs.iter().flat_map(|v| v.cases.iter().map(String::as_str)));
    let families = distinct(vs.iter().map(|v| family(&v.check)));
    assert_eq!(cases.len(), 4, "{cases:?}");
    assert_eq!(families, ["run", "ejecta", "bed", "contact", "energy", "paper", "xcode"]);
    let html = html_of(vs.clone());
    let m = matrix(&html);
    let body = m.split("<tbody>").nth(1).unwrap().split("</tbody>").next().unwrap();
    assert_eq!(body.matches("<tr class=\"case\">").count(), cases.len(), "one row per case: {m}");
    for c in &cases {
        assert!(body.contains(&format!("<th scope=\"row\">{}</th>", esc(c))), "a row for {c}");
    }
    assert_eq!(m.matches("<th class=\"fam\">").count(), families.len(), "one column per family: {m}");
    for f in &families {
        assert!(m.contains(&format!(">{}</a></th>", esc(f))), "a column for {f}");
    }
    // Every row has one cell per family, and the footer one per family.
    for row in body.split("<tr class=\"case\">").skip(1) {
        assert_eq!(row.matches("<td class=\"cell").count(), families.len(), "{row}");
    }
    // The order: banner, matrix, figures, verdicts by check, notes.
    let at = |needle: &str| html.find(needle).unwrap_or_else(|| panic!("{needle} missing"));
    assert!(at("class=\"banner") < at("<table class=\"matrix\">"));
    assert!(at("<table class=\"matrix\">") < at("<h2>Figures</h2>"));
    assert!(at("<h2>Figures</h2>") < at("<img src=\"fig-a.png\""));
    assert!(at("<img src=\"fig-b.png\"") < at("<h2 id=\"verdicts\">"));
    assert!(at("<h2 id=\"verdicts\">") < at("<h2>Notes</h2>"));
    // The CI run passes every gate: the invariant cells are green, the paper's (analogues) are
    // informational, the cross-code cells carry their passed gates.
    let row = body.split("<tr class=\"case\">").nth(1).unwrap();
    assert!(row.contains("<td class=\"cell pass\""), "{row}");
    assert!(row.contains("<td class=\"cell info\""), "{row}");
    assert!(!m.contains("cell fail"), "{m}");
    // The counts of one cell: ci-cone90-ps2's cross-code verdicts.
    let xcode = vs.iter().filter(|v| v.check.starts_with("xcode.") && v.cases == ["ci-cone90-ps2"]);
    let (pass, info) = xcode.fold((0, 0), |(p, i), v| if v.gated { (p + 1, i) } else { (p, i + 1) });
    let first = body.split("<tr class=\"case\">").find(|r| r.contains(">ci-cone90-ps2</th>")).unwrap();
    assert!(first.contains(&format!(">{pass} pass · {info} info</a>")), "{pass} pass, {info} info: {first}");
}

#[test]
fn each_checks_reason_appears_once_and_every_number_is_kept() {
    let vs = ci_verdicts();
    let html = html_of(vs.clone());
    let checks = distinct(vs.iter().map(|v| v.check.as_str()));
    assert_eq!(html.matches("<section class=\"check\"").count(), checks.len(), "one section per check");
    for c in &checks {
        let reason = &vs.iter().find(|v| v.check == *c).unwrap().reason;
        assert_eq!(html.matches(&esc(reason)).count(), 1, "{c}'s reason once: {reason}");
        let head = format!("id=\"check-{c}\"><h4><code>{}</code>", esc(c));
        let sec = html.split(&head).nth(1).unwrap_or_else(|| panic!("section of {c}"));
        let sec = sec.split("</section>").next().unwrap();
        let rows = vs.iter().filter(|v| v.check == *c).count();
        assert_eq!(sec.matches("<tr class=").count(), rows, "{c}: one table row per verdict");
        assert!(sec.find(&esc(reason)).unwrap() < sec.find("<table").unwrap(), "{c}: reason above its table");
    }
    // Every number the verdict table showed: measured, reference and its id, gap, tolerance, the
    // excess, the details and the source.
    for v in &vs {
        for t in [&v.measured_text, &v.reference_text, &v.tolerance, &v.detail, &v.reference_id, &v.source] {
            assert!(html.contains(&esc(t)), "{}: {t} missing", v.name);
        }
        let u = if v.unit == "1" { String::new() } else { format!(" {}", v.unit) };
        if let Some(g) = v.gap {
            let gap = format!("{:+}{u}", ejecta::compare::fmt_num(g));
            assert!(html.contains(&esc(&gap)), "{}: gap {gap} missing", v.name);
        }
        if let (false, Some(e)) = (v.within, v.excess) {
            assert!(html.contains(&ejecta::compare::fmt_num(e)), "{}: excess {e} missing", v.name);
        }
    }
    assert!(!html.contains("<script"), "the report is static");
}

#[test]
fn a_failed_gate_colours_its_cells_and_links_to_its_check() {
    let vs = vec![
        verdict("invariant.mass", &["case-a"], true, true, 1.2, "Mass is conserved to half a gram."),
        verdict("invariant.mass", &["case-b"], true, false, 2.5, "Mass is conserved to half a gram."),
        verdict("invariant.speed", &["case-a"], false, true, 1.1, "Speed is looked at, not gated."),
        verdict("paper.order", &["case-a", "case-b"], false, false, 0.1, "An order across cases."),
        verdict("restitution.pair", &[], true, true, 0.9, "Restitution of a pair, no case."),
    ];
    let html = html_of(vs);
    assert!(html.contains("GATES FAILED"));
    let m = matrix(&html);
    let body = m.split("<tbody>").nth(1).unwrap().split("</tbody>").next().unwrap();
    let rows: Vec<&str> = body.split("<tr class=\"case\">").skip(1).collect();
    assert_eq!(rows.len(), 3, "case-a, case-b and the verdicts without a case: {m}");
    assert_eq!(m.matches("<th class=\"fam\">").count(), 3, "invariant, paper, restitution: {m}");
    // case-a: invariant 1 pass + 1 info → green; case-b: the failed gate → red, first in the text.
    assert!(rows[0].contains("<td class=\"cell pass\" title=\"0 gates failed, 1 passed; 1 informational within tolerance, 0 outside\"><a href=\"#family-invariant\">1 pass · 1 info</a>"), "{}", rows[0]);
    assert!(rows[1].contains("<td class=\"cell fail\""), "{}", rows[1]);
    assert!(rows[1].contains(">1 FAIL</a>"), "{}", rows[1]);
    // The verdict over two cases counts in both rows, once in the footer.
    assert_eq!(body.matches("<a href=\"#family-paper\">1 info</a>").count(), 2, "{body}");
    let foot = m.split("<tfoot>").nth(1).unwrap();
    assert!(foot.contains("<a href=\"#family-invariant\">1 FAIL · 1 pass · 1 info</a>"), "{foot}");
    assert!(foot.contains("<a href=\"#family-paper\">1 info</a>"), "{foot}");
    // An empty cell says so.
    assert!(rows[2].contains("<td class=\"cell none\""), "{}", rows[2]);
    assert!(rows[2].starts_with("<th scope=\"row\">(no case)</th>"), "{}", rows[2]);
    // The failed gate is listed under the matrix, linking to its check's section.
    assert!(html.contains("<a href=\"#check-invariant.mass\"><code>invariant.mass / case-b [native]</code></a>"));
    assert!(html.contains("<section class=\"check\" id=\"check-invariant.mass\">"));
    assert!(html.contains("<h3 id=\"family-invariant\">"));
    assert_eq!(html.matches("Mass is conserved to half a gram.").count(), 1);
    // The failed row says by how much.
    assert!(html.contains("<td class=\"o nw\">FAIL</td>"));
    assert!(html.contains("<td class=\"num nw\">1.000 g</td>"), "outside by 1 g");
}

/// summary.md: one row per (check, reference) of the like-for-like paper comparisons, a per-run
/// check over several runs as the range of their values and gaps with its verdicts counted, the
/// LIGGGHTS verdict of the same reference in its own column; analogues and invariants left out.
#[test]
fn the_paper_table_has_a_row_per_published_value_compared_like_for_like() {
    let paper = |engine: &str, case: &str, measured: f64, within: bool, fit: Fit| Verdict {
        category: Category::Paper,
        reference_id: "s14.mass".into(),
        reference_text: "28 ± 2 g".into(),
        engine: engine.into(),
        fit,
        ..verdict("paper.mass", &[case], true, within, measured, "a reason")
    };
    let verdicts = vec![
        paper("native", "p0", 30.0, true, Fit::Exact),
        paper("native", "p1", 32.5, false, Fit::Exact),
        paper("liggghts", "p0", 31.0, true, Fit::Exact),
        paper("native", "small-bed", 60.0, true, Fit::Analogue),
        verdict("energy.budget", &["p0"], true, true, 0.5, "a bound"),
    ];
    let ev = Evaluation { verdicts, coverage: Vec::new() };
    let refs = ReferenceSet::default();
    let table = ejecta::report::summary_table(&input_of(&ev, &refs));
    let rows: Vec<&str> = table.lines().filter(|l| l.starts_with("| ")).collect();
    assert_eq!(rows.len(), 2, "a header and one row:\n{table}");
    let cells: Vec<&str> = rows[1].trim_matches('|').split(" | ").map(str::trim).collect();
    assert_eq!(
        cells,
        [
            "a quantity (`paper.mass`, `s14.mass`)",
            "28 ± 2 g",
            "30.000–32.500 g (2 runs)",
            "31.0000 g",
            "+29.000 to +31.500 g",
            "native 1 pass, 1 FAIL; LIGGGHTS pass"
        ],
        "{table}"
    );
}
