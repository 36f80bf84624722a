//! index.html: inline CSS, no scripts, figures referenced as the PNG files next to it (each with
//! a link to its SVG). Order: a one-line banner, the summary matrix (cases × check families, each
//! cell coloured by its worst verdict), the failed gates if any, figures, the verdicts grouped by
//! check (each check's reason once, then its rows), notes, runs and provenance, realised
//! restitution, references and their coverage.

use super::plots::Figure;
use super::{ReportInput, restitution_rows};
use crate::compare::{Outcome, Verdict, fmt_num};
use std::fmt::Write;

/// Escapes text for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

const CSS: &str = r#"
body { font-family: "DejaVu Sans", Verdana, sans-serif; margin: 24px auto; max-width: 1280px; color: #222; line-height: 1.4; padding: 0 16px; }
h1 { font-size: 24px; margin-bottom: 4px; } h2 { font-size: 19px; margin-top: 34px; border-bottom: 1px solid #ccc; padding-bottom: 4px; }
.meta { color: #555; font-size: 13px; }
.banner { padding: 12px 16px; border-radius: 6px; font-size: 18px; margin: 16px 0; }
.banner.ok { background: #e3f4e1; border: 1px solid #7cbf74; } .banner.fail { background: #fbe3e1; border: 1px solid #d9776e; }
table { border-collapse: collapse; width: 100%; font-size: 12.5px; margin: 8px 0; }
th, td { border: 1px solid #ddd; padding: 4px 6px; text-align: left; vertical-align: top; }
th { background: #f3f3f3; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.nw { white-space: nowrap; } td.d { width: 34%; } table.verdicts td { overflow-wrap: anywhere; }
tr.pass td.o { background: #dff0d8; font-weight: bold; } tr.fail td.o { background: #f2b8b5; font-weight: bold; }
tr.info td.o { background: #eef1f6; } tr.fail { background: #fff4f3; }
table.matrix { width: auto; font-size: 13px; } table.matrix th, table.matrix td { padding: 5px 10px; white-space: nowrap; }
table.matrix a { color: inherit; text-decoration: none; } table.matrix tfoot th, table.matrix tfoot td { border-top: 2px solid #999; }
.cell.pass, .tag.pass, .key.pass { background: #dff0d8; } .cell.fail, .tag.fail, .key.fail { background: #f2b8b5; font-weight: bold; }
.cell.info, .tag.info, .key.info { background: #eef1f6; } .cell.none { color: #aaa; text-align: center; }
.tag { font-size: 12px; font-weight: normal; padding: 1px 7px; border-radius: 4px; border: 1px solid #ccc; } .key { padding: 0 4px; }
h3 { font-size: 16px; margin-top: 26px; } h4 { font-size: 14px; margin: 18px 0 2px 0; } section.check p { margin: 3px 0; }
p.reason { font-size: 13px; }
.small { font-size: 11.5px; color: #555; }
figure { margin: 18px 0 28px 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 13px; color: #444; margin-top: 6px; }
.nodata { color: #a0401a; font-weight: bold; }
ul.notes li { margin: 3px 0; } code { background: #f5f5f5; padding: 0 3px; }
"#;

fn short(h: &str) -> &str {
    &h[..h.len().min(12)]
}

/// The family of a check id: its prefix before the first `.` (`xcode.depth` → `xcode`).
pub fn family(check: &str) -> &str {
    check.split('.').next().unwrap_or(check)
}

/// An HTML id made of `prefix` and `name`, every character outside `[A-Za-z0-9._-]` replaced.
fn anchor(prefix: &str, name: &str) -> String {
    let clean: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') { c } else { '_' }).collect();
    format!("{prefix}-{clean}")
}

/// The id of a check's section.
fn check_anchor(check: &str) -> String {
    anchor("check", check)
}

/// The id of a family's heading.
fn family_anchor(fam: &str) -> String {
    anchor("family", fam)
}

/// The counts of some verdicts (one cell of the summary matrix, one check or one family).
#[derive(Clone, Copy, Debug, Default)]
struct Tally {
    pass: usize,
    fail: usize,
    info_within: usize,
    info_outside: usize,
}

impl Tally {
    fn of<'a>(vs: impl IntoIterator<Item = &'a Verdict>) -> Tally {
        let mut t = Tally::default();
        for v in vs {
            t.add(v);
        }
        t
    }
    fn add(&mut self, v: &Verdict) {
        match v.outcome() {
            Outcome::Pass => self.pass += 1,
            Outcome::Fail => self.fail += 1,
            Outcome::Info if v.within => self.info_within += 1,
            Outcome::Info => self.info_outside += 1,
        }
    }
    fn info(&self) -> usize {
        self.info_within + self.info_outside
    }
    /// CSS class of the worst verdict: a failed gate, then a passed one, then information.
    fn class(&self) -> &'static str {
        if self.fail > 0 {
            "fail"
        } else if self.pass > 0 {
            "pass"
        } else if self.info() > 0 {
            "info"
        } else {
            "none"
        }
    }
    /// `1 FAIL · 3 pass · 2 info`, or `—` when empty.
    fn text(&self) -> String {
        let mut parts = Vec::new();
        if self.fail > 0 {
            parts.push(format!("{} FAIL", self.fail));
        }
        if self.pass > 0 {
            parts.push(format!("{} pass", self.pass));
        }
        if self.info() > 0 {
            parts.push(format!("{} info", self.info()));
        }
        if parts.is_empty() { "—".into() } else { parts.join(" · ") }
    }
    /// The counts in words (a tooltip).
    fn title(&self) -> String {
        format!(
            "{} gates failed, {} passed; {} informational within tolerance, {} outside",
            self.fail, self.pass, self.info_within, self.info_outside
        )
    }
}

/// Items in order of first appearance, without repeats.
fn first_seen<'a>(items: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for i in items {
        if !out.contains(&i) {
            out.push(i);
        }
    }
    out
}

/// Label of the matrix row of verdicts that name no case.
const NO_CASE: &str = "(no case)";

/// The summary matrix: one row per case (the suite's runs first, then any other case a verdict
/// names), one column per check family (in order of first appearance), each cell coloured by its
/// worst verdict and giving its counts; a footer row counts every verdict once.
pub fn summary_matrix(inp: &ReportInput) -> String {
    let ev = inp.evaluation;
    let families = first_seen(ev.verdicts.iter().map(|v| family(&v.check)));
    let mut cases = first_seen(
        inp.runs
            .iter()
            .map(|r| r.case.name.as_str())
            .chain(ev.verdicts.iter().flat_map(|v| v.cases.iter().map(String::as_str))),
    );
    if ev.verdicts.iter().any(|v| v.cases.is_empty()) {
        cases.push(NO_CASE);
    }
    let in_row = |v: &Verdict, case: &str| {
        if case == NO_CASE { v.cases.is_empty() } else { v.cases.iter().any(|c| c == case) }
    };
    let cell = |t: Tally, fam: &str| {
        format!(
            "<td class=\"cell {}\" title=\"{}\"><a href=\"#{}\">{}</a></td>",
            t.class(),
            esc(&t.title()),
            family_anchor(fam),
            esc(&t.text())
        )
    };
    let mut s = String::from("<table class=\"matrix\">\n<thead><tr><th>case</th>");
    for f in &families {
        let _ = write!(s, "<th class=\"fam\"><a href=\"#{}\">{}</a></th>", family_anchor(f), esc(f));
    }
    s.push_str("</tr></thead>\n<tbody>\n");
    for c in &cases {
        let _ = write!(s, "<tr class=\"case\"><th scope=\"row\">{}</th>", esc(c));
        for f in &families {
            let t = Tally::of(ev.verdicts.iter().filter(|v| family(&v.check) == *f && in_row(v, c)));
            s.push_str(&cell(t, f));
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</tbody>\n<tfoot><tr><th scope=\"row\">all verdicts</th>");
    for f in &families {
        s.push_str(&cell(Tally::of(ev.verdicts.iter().filter(|v| family(&v.check) == *f)), f));
    }
    s.push_str("</tr></tfoot>\n</table>\n");
    s.push_str("<p class=\"small\">Rows: cases; columns: check families (a check id's prefix before its first dot). Each cell is coloured by its worst verdict — <span class=\"key fail\">failed gate</span> over <span class=\"key pass\">passed gate</span> over <span class=\"key info\">informational</span> (not gated: analogues and checks with <code>gate = false</code>) — and links to the family's checks below the figures. A verdict that compares several cases counts in each of their rows; the last row counts every verdict once.</p>\n");
    s
}

/// The verdicts grouped by check: one section per check id (families in order of first
/// appearance), its reason given once under the heading, then a table of its rows.
pub fn check_sections(ev: &crate::compare::Evaluation) -> String {
    let mut s = String::from(
        "<h2 id=\"verdicts\">Verdicts by check</h2>\n<p class=\"small\">Gates decide the exit code. <i>info</i> rows are comparisons that do not gate: analogues (the run matches the paper's physics set-up but not its scale — the CI bed is 80 mm × 100 mm with k_n = 1e6 N/m, the paper's 200 mm × 150 mm with 1.37e7 N/m — so its numbers are not measurements of the paper's), or checks marked <code>gate = false</code> with their reason. Gap = measured − reference; <i>outside by</i> = how far beyond the tolerance.</p>\n",
    );
    let families = first_seen(ev.verdicts.iter().map(|v| family(&v.check)));
    for fam in families {
        let in_fam: Vec<&Verdict> = ev.verdicts.iter().filter(|v| family(&v.check) == fam).collect();
        let t = Tally::of(in_fam.iter().copied());
        let _ = writeln!(
            s,
            "<h3 id=\"{}\">{} <span class=\"tag {}\">{}</span></h3>",
            family_anchor(fam),
            esc(fam),
            t.class(),
            esc(&t.text())
        );
        for check in first_seen(in_fam.iter().map(|v| v.check.as_str())) {
            let rows: Vec<&Verdict> = in_fam.iter().copied().filter(|v| v.check == check).collect();
            s.push_str(&check_section(check, &rows));
        }
    }
    s
}

/// One check's section: heading with its counts, what is shared by all its rows (category,
/// quantity, source, details), its reason once, and the table of its verdicts.
fn check_section(check: &str, rows: &[&Verdict]) -> String {
    let uniform = |f: fn(&Verdict) -> &str| {
        let first = f(rows[0]);
        rows.iter().all(|v| f(v) == first).then_some(first)
    };
    let analogue = |v: &Verdict| v.fit == crate::compare::reference::Fit::Analogue;
    let all_analogue = rows.iter().all(|v| analogue(v));
    let mixed_fit = !all_analogue && rows.iter().any(|v| analogue(v));
    let quantity = uniform(|v| &v.quantity);
    let source = uniform(|v| &v.source).filter(|s| !s.is_empty());
    let detail = uniform(|v| &v.detail);
    let t = Tally::of(rows.iter().copied());
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<section class=\"check\" id=\"{}\"><h4><code>{}</code> <span class=\"tag {}\">{}</span></h4>",
        check_anchor(check),
        esc(check),
        t.class(),
        esc(&t.text())
    );
    let mut meta = vec![first_seen(rows.iter().map(|v| v.category.label())).join(" / ")];
    if all_analogue {
        meta[0].push_str(" (analogue)");
    }
    if let Some(q) = quantity {
        meta.push(esc(q));
    }
    if let Some(src) = source {
        meta.push(format!("source: {}", esc(src)));
    }
    let _ = writeln!(s, "<p class=\"small\">{}</p>", meta.join(" · "));
    for r in first_seen(rows.iter().map(|v| v.reason.as_str())).into_iter().filter(|r| !r.is_empty()) {
        let _ = writeln!(s, "<p class=\"reason\"><b>Reason:</b> {}</p>", esc(r));
    }
    if let Some(d) = detail.filter(|d| !d.is_empty()) {
        let _ = writeln!(s, "<p class=\"small\">details: {}</p>", esc(d));
    }
    let row_source = |v: &Verdict| source.is_none() && !v.source.is_empty() && !v.reference_id.is_empty();
    let details_col = rows.iter().any(|v| (detail.is_none() && !v.detail.is_empty()) || row_source(v));
    s.push_str("<table class=\"verdicts\"><tr><th>case(s)</th><th>engine</th>");
    if quantity.is_none() {
        s.push_str("<th>quantity</th>");
    }
    s.push_str("<th>measured</th><th>reference</th><th>gap</th><th>tolerance</th><th>outside by</th><th>verdict</th>");
    if details_col {
        s.push_str("<th>details</th>");
    }
    s.push_str("</tr>\n");
    for v in rows {
        let cls = match v.outcome() {
            Outcome::Pass => "pass",
            Outcome::Fail => "fail",
            Outcome::Info => "info",
        };
        let u = if v.unit == "1" { String::new() } else { format!(" {}", v.unit) };
        let gap = v.gap.map(|g| format!("{:+}{u}", fmt_num(g))).unwrap_or_default();
        let by = match (v.within, v.excess) {
            (false, Some(e)) if v.statistical => format!("α − p = {}", fmt_num(e)),
            (false, Some(e)) => format!("{}{u}", fmt_num(e)),
            (false, None) => "condition not met".into(),
            _ => String::new(),
        };
        let _ = write!(s, "<tr class=\"{cls}\"><td>{}</td><td>{}</td>", esc(&v.cases.join(", ")), esc(&v.engine));
        if quantity.is_none() {
            let _ = write!(s, "<td>{}</td>", esc(&v.quantity));
        }
        let _ = write!(
            s,
            "<td class=\"num\">{}</td><td>{}{}</td><td class=\"num nw\">{}</td><td>{}</td><td class=\"num nw\">{}</td><td class=\"o nw\">{}{}</td>",
            esc(&v.measured_text),
            esc(&v.reference_text),
            if v.reference_id.is_empty() {
                String::new()
            } else {
                format!("<br><code class=\"small\">{}</code>", esc(&v.reference_id))
            },
            esc(&gap),
            esc(&v.tolerance),
            esc(&by),
            esc(v.outcome_label()),
            if mixed_fit && analogue(v) { " (analogue)" } else { "" }
        );
        if details_col {
            let mut d = if detail.is_none() { esc(&v.detail) } else { String::new() };
            if row_source(v) {
                if !d.is_empty() {
                    d.push_str("<br>");
                }
                let _ = write!(d, "source: {}", esc(&v.source));
            }
            let _ = write!(s, "<td class=\"small d\">{d}</td>");
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table></section>\n");
    s
}

/// The page.
pub fn page(inp: &ReportInput, figs: &[Figure]) -> String {
    let ev = inp.evaluation;
    let (pass, fail, info) = ev.counts();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ejecta validation: {}</title><style>{CSS}</style></head><body>",
        esc(&inp.suite)
    );
    let _ = writeln!(
        s,
        "<h1>ejecta validation report — suite <code>{}</code></h1>\n<div class=\"meta\">{}<br>generated {} by <code>{}</code> · ejecta {} ({}) · engines: {} · validation wall time {:.0} s · tolerances: <code>{}</code></div>",
        esc(&inp.suite),
        esc(&inp.description),
        esc(&inp.generated_utc),
        esc(&inp.command),
        crate::provenance::VERSION,
        esc(crate::provenance::GIT_REV),
        esc(&inp.engines.join(", ")),
        inp.wall_time_s,
        esc(&inp.tolerances_path)
    );
    let ok = fail == 0;
    let _ = writeln!(
        s,
        "<div class=\"banner {}\"><b>{}</b> — {pass} gates passed, {fail} failed, {info} informational comparisons, {} runs.</div>",
        if ok { "ok" } else { "fail" },
        if ok { "ALL GATES PASS" } else { "GATES FAILED" },
        inp.runs.len()
    );
    s.push_str(&summary_matrix(inp));
    if !ok {
        s.push_str("<p><b>Failed gates:</b></p><ul>");
        for v in ev.failures() {
            let _ = write!(
                s,
                "<li><a href=\"#{}\"><code>{}</code></a>: {}</li>",
                check_anchor(&v.check),
                esc(&v.name),
                esc(&v.summary())
            );
        }
        s.push_str("</ul>\n");
    }

    // ---- figures
    s.push_str("<h2>Figures</h2>\n");
    for f in figs {
        let _ = writeln!(
            s,
            "<figure id=\"{stem}\"><img src=\"{stem}.png\" width=\"{w}\" alt=\"{title}\"><figcaption><b>{title}.</b> {nodata}{cap} <a href=\"{stem}.svg\">SVG</a></figcaption></figure>",
            stem = esc(&f.stem),
            w = f.size.0,
            title = esc(&f.title),
            nodata = if f.has_data {
                String::new()
            } else {
                "<span class=\"nodata\">No data for this figure.</span> ".into()
            },
            cap = esc(&f.caption)
        );
    }

    // ---- verdicts, one section per check
    s.push_str(&check_sections(ev));

    if !inp.notes.is_empty() {
        s.push_str("<h2>Notes</h2><ul class=\"notes\">");
        for n in &inp.notes {
            let _ = write!(s, "<li>{}</li>", esc(n));
        }
        s.push_str("</ul>\n");
    }

    // ---- runs
    s.push_str("<h2>Runs, packing and provenance</h2>\n<table><tr><th>case</th><th>engine</th><th>status / stop</th><th>ejected (g)</th><th>depth final / max (mm)</th><th>packing global / core</th><th>grains</th><th>k_n (N/m)</th><th>h (s)</th><th>simulated (s)</th><th>steps</th><th>wall (s)</th><th>particle-steps/s</th><th>threads</th><th>max overlap</th><th>provenance</th></tr>\n");
    for r in inp.runs {
        let x = &r.result;
        let p = &x.provenance;
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td>{}<br><span class=\"small\">{}</span></td><td>{:?}<br>{}</td><td class=\"num\">{}</td><td class=\"num\">{} / {}</td><td class=\"num\">{} / {}</td><td class=\"num\">{}</td><td class=\"num\">{:e}</td><td class=\"num\">{:.3e}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{:.1}{}</td><td class=\"num\">{:.3e}</td><td class=\"num\">{}</td><td class=\"num\">{:.2} %</td><td class=\"small\">rev {} · case {} · bed {} · started {}<br>{}</td></tr>",
            esc(&r.case.name),
            esc(&r.engine),
            esc(&p.engine_version),
            x.status,
            esc(&x.stop_reason),
            fmt_num(x.ejected_mass_g),
            fmt_num(x.penetration_depth_mm_final),
            fmt_num(x.penetration_depth_mm_max),
            fmt_num(x.packing_fraction_global),
            fmt_num(x.packing_fraction_core),
            x.n_grains,
            r.case.kn,
            r.case.h,
            fmt_num(x.sim_time_s),
            x.steps,
            x.wall_time_s,
            if r.reused { " (reused)" } else { "" },
            x.particle_steps_per_s,
            p.threads,
            x.max_overlap_percent,
            esc(&p.git_rev),
            esc(short(&p.case_hash)),
            esc(short(&p.bed_content_hash)),
            esc(&p.started_utc),
            esc(&r.dir.display().to_string())
        );
    }
    s.push_str("</table>\n");

    // ---- restitution
    let rows = restitution_rows(inp);
    s.push_str("<h2>Realised restitution</h2>\n");
    if rows.is_empty() {
        s.push_str("<p class=\"nodata\">No engine measured its realised restitution.</p>");
    } else {
        s.push_str("<table><tr><th>engine</th><th>pair</th><th>case constants</th><th>nominal ε_n</th><th>realised ε_n</th><th>relative error</th><th>measured by</th></tr>");
        for r in &rows {
            let _ = write!(
                s,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{:.5}</td><td class=\"num\">{:+.3} %</td><td class=\"small\">{}</td></tr>",
                esc(&r.engine),
                esc(&r.pair),
                esc(&r.case),
                r.nominal,
                r.realised,
                (r.realised / r.nominal - 1.0) * 100.0,
                esc(&r.source)
            );
        }
        s.push_str("</table>");
        if !rows.iter().any(|r| r.engine != "native") {
            s.push_str("<p class=\"small\">No other engine's realised restitution is recorded yet (reference/cross-code/).</p>");
        }
    }

    // ---- references
    s.push_str("<h2>References and what this suite compared</h2>\n");
    for (f, path) in inp.references.files.iter().zip(&inp.references.paths) {
        let _ = write!(
            s,
            "<p><b>{}</b> (<code>{}</code>): {}<br><span class=\"small\">{}</span></p>",
            esc(&f.name),
            esc(&path.display().to_string()),
            esc(&f.title),
            esc(&f.notes)
        );
    }
    s.push_str("<table><tr><th>reference</th><th>kind</th><th>quantity</th><th>value / statement</th><th>set-up</th><th>source</th><th>in this suite</th></tr>");
    for c in &ev.coverage {
        let Some(r) = inp.references.get(&c.reference) else { continue };
        let _ = write!(
            s,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}{}</td><td class=\"small\">{}</td><td class=\"small\">{}</td><td class=\"small\">{}</td></tr>",
            esc(&r.id),
            esc(r.kind.label()),
            esc(r.quantity.label()),
            esc(&r.display()),
            if r.note.is_empty() {
                String::new()
            } else {
                format!("<br><span class=\"small\">{}</span>", esc(&r.note))
            },
            esc(&r.setup.display()),
            esc(&r.source),
            esc(&c.status)
        );
    }
    s.push_str("</table>\n<p class=\"small\">Add your own measurements as another reference file (format: reference/README.md) and pass it with <code>--reference FILE</code>.</p>\n</body></html>\n");
    s
}
