//! index.html: inline CSS, no scripts, figures referenced as the PNG files next to it (each with
//! a link to its SVG). Order: verdict summary, notes, figures, runs and provenance, realised
//! restitution, references and their coverage.

use super::plots::Figure;
use super::{ReportInput, restitution_rows};
use crate::compare::{Outcome, fmt_num};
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
.small { font-size: 11.5px; color: #555; }
figure { margin: 18px 0 28px 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 13px; color: #444; margin-top: 6px; }
.nodata { color: #a0401a; font-weight: bold; }
ul.notes li { margin: 3px 0; } code { background: #f5f5f5; padding: 0 3px; }
"#;

fn short(h: &str) -> &str {
    &h[..h.len().min(12)]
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
    if !ok {
        s.push_str("<p><b>Failed gates:</b></p><ul>");
        for v in ev.failures() {
            let _ = write!(
                s,
                "<li><code>{}</code>: {}<br><span class=\"small\">reason: {}</span></li>",
                esc(&v.name),
                esc(&v.summary()),
                esc(&v.reason)
            );
        }
        s.push_str("</ul>");
    }

    // ---- summary table
    s.push_str("<h2>Verdicts</h2>\n<p class=\"small\">Gates decide the exit code. <i>info</i> rows are comparisons that do not gate: analogues (the run matches the paper's physics set-up but not its scale — the CI bed is 80 mm × 100 mm with k_n = 1e6 N/m, the paper's 200 mm × 150 mm with 1.37e7 N/m — so its numbers are not measurements of the paper's), or checks marked <code>gate = false</code> with their reason. Gap = measured − reference; <i>outside by</i> = how far beyond the tolerance.</p>\n");
    s.push_str("<table class=\"verdicts\"><tr><th>outcome</th><th>check · kind · quantity</th><th>case(s) [engine]</th><th>measured</th><th>reference</th><th>gap</th><th>tolerance</th><th>outside by</th><th>details, source and reason</th></tr>\n");
    let mut order: Vec<&crate::compare::Verdict> = ev.verdicts.iter().collect();
    order.sort_by_key(|v| match v.outcome() {
        Outcome::Fail => 0,
        Outcome::Pass => 1,
        Outcome::Info => 2,
    });
    for v in order {
        let cls = match v.outcome() {
            Outcome::Pass => "pass",
            Outcome::Fail => "fail",
            Outcome::Info => "info",
        };
        let u = if v.unit == "1" { String::new() } else { format!(" {}", v.unit) };
        let cases = if v.cases.len() > 3 { format!("{} runs", v.cases.len()) } else { v.cases.join(", ") };
        let gap = v.gap.map(|g| format!("{:+}{u}", fmt_num(g))).unwrap_or_default();
        let by = match (v.within, v.excess) {
            (false, Some(e)) if v.tolerance.starts_with("p ≥") => format!("α − p = {}", fmt_num(e)),
            (false, Some(e)) => format!("{}{u}", fmt_num(e)),
            (false, None) => "condition not met".into(),
            _ => String::new(),
        };
        let _ = writeln!(
            s,
            "<tr class=\"{cls}\"><td class=\"o nw\">{}</td><td><code>{}</code>{}<br><span class=\"small\">{}{} · {}</span></td><td>{} [{}]</td><td class=\"num\">{}</td><td>{}</td><td class=\"num nw\">{}</td><td>{}</td><td class=\"num nw\">{}</td><td class=\"small d\">{}{}<br><i>{}</i></td></tr>",
            esc(v.outcome_label()),
            esc(&v.check),
            if v.reference_id.is_empty() {
                String::new()
            } else {
                format!("<br><code class=\"small\">{}</code>", esc(&v.reference_id))
            },
            esc(v.category.label()),
            if v.fit == crate::compare::reference::Fit::Analogue { " (analogue)" } else { "" },
            esc(&v.quantity),
            esc(&cases),
            esc(&v.engine),
            esc(&v.measured_text),
            esc(&v.reference_text),
            esc(&gap),
            esc(&v.tolerance),
            esc(&by),
            esc(&v.detail),
            if v.source.is_empty() || v.reference_id.is_empty() {
                String::new()
            } else {
                format!("<br>source: {}", esc(&v.source))
            },
            esc(&v.reason)
        );
    }
    s.push_str("</table>\n");

    if !inp.notes.is_empty() {
        s.push_str("<h2>Notes</h2><ul class=\"notes\">");
        for n in &inp.notes {
            let _ = write!(s, "<li>{}</li>", esc(n));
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
