//! The report's figures, drawn with plotters into PNG and SVG with the committed DejaVu Sans font
//! (assets/fonts, compiled into the binary; no system font lookup). A figure without data is still
//! drawn, and says in the picture that it has none and why.

use super::ReportInput;
use crate::case::presets::PROJECTILES;
use crate::compare::reference::{Fit, Kind, Match, Quantity, Reference, Scalar};
use crate::compare::{Category, RunData, fmt_num};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// The font every figure uses (DejaVu Sans, see assets/fonts/LICENSE-DejaVu.txt).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";

/// Registers the committed font with plotters (idempotent).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_err() {
            panic!("the committed font assets/fonts/DejaVuSans.ttf does not parse");
        }
    });
}

/// One figure written: its base name, caption and whether it shows data.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Figure {
    /// File stem: `<stem>.png` and `<stem>.svg` in the report directory.
    pub stem: String,
    /// Title.
    pub title: String,
    /// Caption in words (what is drawn, what is missing).
    pub caption: String,
    /// Pixel size of the PNG.
    pub size: (u32, u32),
    /// False when the figure only says that there is no data.
    pub has_data: bool,
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Renders `$draw` (an expression using the drawing area `$root`) into PNG and SVG.
macro_rules! render {
    ($dir:expr, $stem:expr, $size:expr, |$root:ident| $body:block) => {{
        let png = $dir.join(format!("{}.png", $stem));
        let svg = $dir.join(format!("{}.svg", $stem));
        {
            let area = BitMapBackend::new(&png, $size).into_drawing_area();
            area.fill(&WHITE).map_err(|e| e.to_string())?;
            {
                let $root = &area;
                let r: DrawResult<BitMapBackend<'_>> = (|| $body)();
                r.map_err(|e| format!("{}: {e}", png.display()))?;
            }
            area.present().map_err(|e| format!("{}: {e}", png.display()))?;
        }
        {
            let area = SVGBackend::new(&svg, $size).into_drawing_area();
            area.fill(&WHITE).map_err(|e| e.to_string())?;
            {
                let $root = &area;
                let r: DrawResult<SVGBackend<'_>> = (|| $body)();
                r.map_err(|e| format!("{}: {e}", svg.display()))?;
            }
            area.present().map_err(|e| format!("{}: {e}", svg.display()))?;
        }
        Ok::<(), String>(())
    }};
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];
const GREY: RGBColor = RGBColor(110, 110, 110);
const PAPER: RGBColor = RGBColor(20, 20, 20);

/// Draws the series legend of `chart` at `pos` in the report's style.
fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    pos: SeriesLabelPosition,
    size: u32,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .position(pos)
        .label_font(font(size))
        .border_style(GREY)
        .background_style(WHITE.mix(0.85))
        .draw()
}

fn color(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().color(&BLACK)
}

/// Draws `title` centred in a 40-pixel band across the top of `root` and returns the area below it.
fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let width = root.dim_in_pixel().0;
    let (head, body) = root.split_vertically(40);
    head.draw(&Text::new(
        title.to_string(),
        (width as i32 / 2, 20),
        font(20).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(body)
}

/// A panel that only says why it is empty.
fn no_data<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, title: &str, lines: &[String]) -> DrawResult<DB> {
    let (w, h) = root.dim_in_pixel();
    root.draw(&Rectangle::new([(8, 8), (w as i32 - 8, h as i32 - 8)], GREY.stroke_width(1)))?;
    root.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, h as i32 / 2 - 20 - 11 * lines.len() as i32),
        font(20).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    for (k, l) in lines.iter().enumerate() {
        root.draw(&Text::new(
            l.clone(),
            (w as i32 / 2, h as i32 / 2 + 10 + 22 * k as i32 - 11 * lines.len() as i32),
            font(15).color(&GREY).pos(Pos::new(HPos::Center, VPos::Center)),
        ))?;
    }
    Ok(())
}

fn material_label(case: &crate::case::Case) -> String {
    crate::compare::reference::material_name(case).map(str::to_string).unwrap_or_else(|| {
        let g = &case.materials.grain;
        format!("μs={} εn={} εt={}", g.mu_s, g.eps_n, g.eps_t)
    })
}

fn bed_label(case: &crate::case::Case) -> String {
    case.bed.preset.clone().unwrap_or_else(|| "custom bed".into())
}

fn fits_projectile(r: &Reference, run: &RunData) -> bool {
    r.setup.fit(&run.case) != Fit::None
}

fn projectile_order(name: &str) -> usize {
    PROJECTILES.iter().position(|p| *p == name).unwrap_or(PROJECTILES.len())
}

// ------------------------------------------------------------------------------------------ 1

/// Which contact conventions a native run follows, in words, when they are another code's or not
/// the paper's; empty for the paper's (pkdgrav's) and for external engines, which always run
/// their own.
fn conventions_label(case: &crate::case::Case, engine: &str) -> &'static str {
    use crate::case::Engine;
    if engine != Engine::Native.name() {
        return "";
    }
    let own = Engine::Native.conventions(case);
    if own == Engine::Liggghts.conventions(case) {
        "LIGGGHTS' conventions"
    } else if own == Engine::Yade.conventions(case) {
        "YADE's conventions"
    } else if own.slip == crate::engine::SlipRule::Pkdgrav
        && own.frame == crate::engine::SpringFrame::Pkdgrav
        && !own.clip
        && own.walls == crate::case::WallMesh::Exact
        && own.kt == crate::case::KtConvention::Ratio
    {
        ""
    } else {
        "custom conventions"
    }
}

/// The series of the ejected-mass figure a run or member belongs to: parameter set, engine and
/// (for native runs in another code's conventions) the conventions.
fn mass_series(case: &crate::case::Case, engine: &str) -> String {
    let mat = material_label(case);
    match conventions_label(case, engine) {
        "" => format!("{mat} [{engine}]"),
        conv => format!("{mat} [{engine}, {conv}]"),
    }
}

/// What one bar slot shows: a run's ejected mass (g), or the state of a member without one.
enum Slot {
    Mass(f64),
    Pending(String),
}

/// One panel (one bed) of the ejected-mass figure.
struct MassPanel<'a> {
    bed: String,
    series: Vec<String>,
    /// (group, series, what is shown).
    bars: Vec<(usize, usize, Slot)>,
    /// (group, series of the run it describes, reference, exact fit).
    marks: Vec<(usize, Option<usize>, &'a Reference, bool)>,
}

const XCODE: [(&str, RGBColor); 2] = [("liggghts", RGBColor(200, 80, 0)), ("yade", RGBColor(120, 40, 160))];

fn xcode_color(engine: Option<&str>) -> RGBColor {
    XCODE.iter().find(|(e, _)| Some(*e) == engine).map_or(GREY, |(_, c)| *c)
}

/// Ejected mass per projectile, one panel per bed (the layout of S14 Figs. 5 and 6), one bar
/// per parameter set and engine, with the paper's values (mean ± σ markers, ranges as bands) and
/// the recorded values of the other codes wherever an entry describes a run of the panel.
/// Campaign members without a result are drawn as an empty outline labelled with their state.
pub fn ejected_mass(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let mut groups: Vec<String> = inp
        .runs
        .iter()
        .map(|r| r.case.projectile.name.clone())
        .chain(inp.pending.iter().map(|p| p.case.projectile.name.clone()))
        .collect();
    groups.sort_by_key(|g| (projectile_order(g), g.clone()));
    groups.dedup();
    let mut beds: Vec<String> =
        inp.runs.iter().map(|r| bed_label(&r.case)).chain(inp.pending.iter().map(|p| bed_label(&p.case))).collect();
    beds.sort();
    beds.dedup();
    let refs: Vec<&Reference> = inp
        .references
        .entries()
        .filter(|r| r.quantity == Quantity::EjectedMass && (r.value.is_some() || r.range.is_some()))
        .collect();
    let mut panels: Vec<MassPanel> = Vec::new();
    for bed in &beds {
        let runs: Vec<&RunData> = inp.runs.iter().filter(|r| &bed_label(&r.case) == bed).collect();
        let pending: Vec<&super::Pending> = inp.pending.iter().filter(|p| &bed_label(&p.case) == bed).collect();
        let members: Vec<(&crate::case::Case, &str)> = runs
            .iter()
            .map(|r| (&r.case, r.engine.as_str()))
            .chain(pending.iter().map(|p| (&p.case, p.engine.as_str())))
            .collect();
        // Runs of one projectile that share a parameter set, engine and conventions but differ
        // otherwise (speed, …) each get their own bar, named by their case; runs that differ only
        // in the impact point (one statistical sample, `compare::sample_key`) share one bar, their
        // mean ± 1σ.
        type Names = std::collections::HashMap<(String, String), std::collections::BTreeSet<String>>;
        let (mut cases_of, mut setups_of) = (Names::default(), Names::default());
        for (case, engine) in &members {
            let key = (case.projectile.name.clone(), mass_series(case, engine));
            cases_of.entry(key.clone()).or_default().insert(case.name.clone());
            setups_of.entry(key).or_default().insert(crate::compare::sample_key(case));
        }
        let series_of = |case: &crate::case::Case, engine: &str| {
            let base = mass_series(case, engine);
            let key = (case.projectile.name.clone(), base.clone());
            let n = cases_of.get(&key).map_or(0, |c| c.len());
            let one_setup = setups_of.get(&key).is_some_and(|s| s.len() == 1);
            match (n, one_setup) {
                (0 | 1, _) => base,
                (n, true) => format!("{base} · {n} impact points"),
                (_, false) => format!("{base} · {}", case.name),
            }
        };
        let mut series: Vec<String> = members.iter().map(|(c, e)| series_of(c, e)).collect();
        series.sort();
        series.dedup();
        let slot = |case: &crate::case::Case, engine: &str| {
            let g = groups.iter().position(|g| *g == case.projectile.name).unwrap_or(0);
            let s = series.iter().position(|s| *s == series_of(case, engine)).unwrap_or(0);
            (g, s)
        };
        let mut bars = Vec::new();
        for r in &runs {
            let (g, s) = slot(&r.case, &r.engine);
            bars.push((g, s, Slot::Mass(r.result.ejected_mass_g)));
        }
        for p in &pending {
            let (g, s) = slot(&p.case, &p.engine);
            bars.push((g, s, Slot::Pending(p.state.clone())));
        }
        let mut marks = Vec::new();
        for (gi, g) in groups.iter().enumerate() {
            let in_group: Vec<&&RunData> = runs.iter().filter(|x| &x.case.projectile.name == g).collect();
            for r in &refs {
                if let Some(run) = in_group.iter().find(|x| fits_projectile(r, x)) {
                    let exact = r.setup.fit(&run.case) == Fit::Exact;
                    let s = (r.kind == Kind::CrossCode).then(|| slot(&run.case, &run.engine).1);
                    marks.push((gi, s, *r, exact));
                }
            }
        }
        panels.push(MassPanel { bed: bed.clone(), series, bars, marks });
    }
    let n_panels = panels.len().max(1);
    let size = (1000, if n_panels == 1 { 520 } else { 60 + 400 * n_panels as u32 });
    let stem = "fig-ejected-mass";
    let title = "Ejected mass per projectile and parameter set";
    let has_data = !groups.is_empty();
    let ymax = inp
        .runs
        .iter()
        .map(|r| r.result.ejected_mass_g)
        .chain(panels.iter().flat_map(|p| p.marks.iter()).map(|m| {
            m.2.range
                .map(|x| x[1])
                .or(m.2.value.map(|v| v + m.2.uncertainty.as_ref().map_or(0.0, |u| u.sigma)))
                .unwrap_or(0.0)
        }))
        .fold(1.0, f64::max);
    // Headroom above the tallest bar for the legend in the upper left (about 7 % of the axis per
    // legend entry).
    let entries = panels
        .iter()
        .map(|p| {
            let mut engines: Vec<Option<&str>> =
                p.marks.iter().filter(|m| m.2.kind == Kind::CrossCode).map(|m| m.2.engine.as_deref()).collect();
            engines.sort();
            engines.dedup();
            let paper: Vec<bool> =
                p.marks.iter().filter(|m| m.2.kind != Kind::CrossCode && m.2.range.is_none()).map(|m| m.3).collect();
            let kinds = usize::from(paper.contains(&true)) + usize::from(paper.contains(&false));
            let ranges = usize::from(p.marks.iter().any(|m| m.2.range.is_some()));
            p.series.len() + engines.len() + kinds + ranges
        })
        .max()
        .unwrap_or(1);
    let ymax = ymax * (1.12 + 0.07 * entries as f64);
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no runs in this suite".into()]);
        }
        let body = if n_panels == 1 { root.clone() } else { titled(root, title)? };
        let areas = body.split_evenly((n_panels, 1));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let caption = if n_panels == 1 { title.to_string() } else { format!("bed {}", panel.bed) };
            mass_panel(area, &caption, &groups, panel, ymax)?;
        }
        Ok(())
    })?;
    let n_paper: usize = panels.iter().flat_map(|p| p.marks.iter()).filter(|m| m.2.kind != Kind::CrossCode).count();
    let n_xcode: usize = panels.iter().flat_map(|p| p.marks.iter()).filter(|m| m.2.kind == Kind::CrossCode).count();
    let n_pending = inp.pending.len();
    let exp: Vec<&Reference> = inp
        .references
        .entries()
        .filter(|r| r.kind == Kind::Experiment && r.quantity == Quantity::EjectedMass)
        .collect();
    let mut caption = format!(
        "Bars: ejected mass (paper criterion) of each run, grouped by projectile{}; one colour per parameter set and engine (and, for native runs in another code's conventions, those conventions). Runs that differ only in the impact point share one bar: their mean, each run a white dot, ± 1σ in black, and how many of the members are done. {n_paper} paper values drawn; grey markers and bands are paper-scale values shown for orientation only where the run is not the paper's set-up. {n_xcode} recorded values of the other codes drawn as diamonds on the bar of the case they were recorded for.",
        if n_panels > 1 { ", one panel per bed" } else { "" }
    );
    if n_pending > 0 {
        caption.push_str(&format!(
            " {n_pending} campaign members without a result are drawn as empty outlines labelled with their state."
        ));
    }
    caption.push_str(if exp.is_empty() {
        " No experimental masses are loaded."
    } else {
        " The experimental masses per projectile (Makabe & Yano 2008) are only in S14 Fig. 2 and are not available as numbers, so no experiment range can be drawn; the experiment's ordering (the 90° cone ejects the most) is checked as an ordering verdict."
    });
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

/// Draws one bed's panel of the ejected-mass figure.
fn mass_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: &str,
    groups: &[String],
    panel: &MassPanel,
    ymax: f64,
) -> DrawResult<DB> {
    let n = groups.len().max(1);
    let ns = panel.series.len().max(1);
    let mut chart = ChartBuilder::on(area)
        .caption(caption, font(if caption.starts_with("bed ") { 16 } else { 20 }))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), 0.0..ymax)?;
    let names = groups.to_vec();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n + 1)
        .x_label_formatter(&|x: &f64| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 {
                names.get(k as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .y_desc("ejected mass (g)")
        .label_style(font(14))
        .axis_desc_style(font(15))
        .draw()?;
    let width = (0.7 / ns as f64).min(0.3);
    let bar_x0 = |gi: usize, si: usize| gi as f64 - 0.5 * width * ns as f64 - 0.1 + si as f64 * width;
    // Ranges first (behind the bars).
    let mut range_legend = false;
    for (gi, _, r, exact) in &panel.marks {
        if let Some([lo, hi]) = r.range {
            let x = *gi as f64;
            let c = if *exact { RGBColor(120, 170, 120) } else { RGBColor(190, 190, 190) };
            let s = chart
                .draw_series(std::iter::once(Rectangle::new([(x - 0.45, lo), (x + 0.45, hi)], c.mix(0.35).filled())))?;
            if !range_legend {
                range_legend = true;
                s.label(format!("S14 range {lo}–{hi} g ({})", if *exact { "same set-up" } else { "paper scale" }))
                    .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], c.mix(0.35).filled()));
            }
        }
    }
    for (si, name) in panel.series.iter().enumerate() {
        let c = color(si);
        // Each projectile's bar of this series: the mean of its runs (one run: its mass), with
        // the runs as dots and ± 1σ when there are several (a scatter).
        let mut slots: Vec<(usize, Vec<f64>, usize)> = Vec::new();
        for (gi, _, slot) in panel.bars.iter().filter(|b| b.1 == si) {
            let k = match slots.iter().position(|x| x.0 == *gi) {
                Some(k) => k,
                None => {
                    slots.push((*gi, Vec::new(), 0));
                    slots.len() - 1
                }
            };
            match slot {
                Slot::Mass(m) => slots[k].1.push(*m),
                Slot::Pending(_) => slots[k].2 += 1,
            }
        }
        let bars: Vec<Rectangle<(f64, f64)>> = slots
            .iter()
            .filter(|x| !x.1.is_empty())
            .map(|(gi, ms, _)| {
                let x0 = bar_x0(*gi, si);
                let mean = ms.iter().sum::<f64>() / ms.len() as f64;
                Rectangle::new([(x0, 0.0), (x0 + width * 0.92, mean)], c.filled())
            })
            .collect();
        chart
            .draw_series(bars)?
            .label(name.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], c.filled()));
        for (gi, ms, n_pending) in slots.iter().filter(|x| !x.1.is_empty()) {
            let xc = bar_x0(*gi, si) + width * 0.46;
            let s = crate::compare::stats::Sample::of(ms);
            if ms.len() > 1 {
                chart.draw_series(ms.iter().map(|m| Circle::new((xc, *m), 3, WHITE.filled())))?;
                chart.draw_series(std::iter::once(ErrorBar::new_vertical(
                    xc,
                    s.mean - s.sd,
                    s.mean,
                    s.mean + s.sd,
                    BLACK.stroke_width(1),
                    8,
                )))?;
            }
            if *n_pending > 0 {
                chart.draw_series(std::iter::once(Text::new(
                    format!("{} of {} done", ms.len(), ms.len() + n_pending),
                    (xc, ms.iter().copied().fold(s.mean + s.sd.max(0.0), f64::max) + 0.03 * ymax),
                    font(11).color(&c).transform(FontTransform::Rotate270).pos(Pos::new(HPos::Left, VPos::Center)),
                )))?;
            }
        }
        // A bar without any run: an outline labelled with its members' states.
        for (gi, _, _) in slots.iter().filter(|x| x.1.is_empty()) {
            let mut states: Vec<&str> = Vec::new();
            for (_, _, slot) in panel.bars.iter().filter(|b| b.1 == si && b.0 == *gi) {
                if let Slot::Pending(state) = slot {
                    states.push(state);
                }
            }
            let label = match states.as_slice() {
                [one] => one.to_string(),
                many => format!("{} members: {}", many.len(), {
                    let mut u = many.to_vec();
                    u.sort();
                    u.dedup();
                    u.join(", ")
                }),
            };
            let x0 = bar_x0(*gi, si);
            let h = 0.06 * ymax;
            chart
                .draw_series(std::iter::once(Rectangle::new([(x0, 0.0), (x0 + width * 0.92, h)], c.stroke_width(2))))?;
            chart.draw_series(std::iter::once(Text::new(
                label,
                (x0 + width * 0.46, h * 1.15),
                font(12).color(&c).transform(FontTransform::Rotate270).pos(Pos::new(HPos::Left, VPos::Center)),
            )))?;
        }
    }
    let mut legend_done = (false, false);
    let mut xcode_legend: Vec<String> = Vec::new();
    for (k, (gi, series, r, exact)) in panel.marks.iter().enumerate() {
        let (Some(v), None) = (r.value, r.range) else { continue };
        if r.kind == Kind::CrossCode {
            // On the bar of the case it was recorded for.
            let x = bar_x0(*gi, series.unwrap_or(0)) + width * 0.46;
            let c = xcode_color(r.engine.as_deref());
            let engine = r.engine.clone().unwrap_or_else(|| "other code".into());
            let s = chart.draw_series(std::iter::once(
                EmptyElement::at((x, v)) + Polygon::new(vec![(0, -7), (6, 0), (0, 7), (-6, 0)], c.filled()),
            ))?;
            if !xcode_legend.contains(&engine) {
                s.label(format!("{engine}, recorded on the same case")).legend(move |(x, y)| {
                    Polygon::new(vec![(x + 9, y - 6), (x + 14, y), (x + 9, y + 6), (x + 4, y)], c.filled())
                });
                xcode_legend.push(engine);
            }
            continue;
        }
        let slot = panel.marks[..k]
            .iter()
            .filter(|m| m.0 == *gi && m.2.range.is_none() && m.2.kind != Kind::CrossCode)
            .count();
        let x = *gi as f64 + 0.5 * width * ns as f64 - 0.02 + 0.11 * slot as f64;
        let sigma = r.uncertainty.as_ref().map_or(0.0, |u| u.sigma);
        let style = if *exact { PAPER.stroke_width(2) } else { GREY.stroke_width(2) };
        chart.draw_series(std::iter::once(ErrorBar::new_vertical(x, v - sigma, v, v + sigma, style, 10)))?;
        let tag = r.setup.bed.as_ref().map(|b| b.display().replace("paper-", "")).unwrap_or_default();
        chart.draw_series(std::iter::once(Text::new(
            format!(" {tag}"),
            (x + 0.012, v),
            font(12).color(if *exact { &PAPER } else { &GREY }).pos(Pos::new(HPos::Left, VPos::Center)),
        )))?;
        let s = chart.draw_series(std::iter::once(Circle::new((x, v), 5, style.filled())))?;
        let k = usize::from(!*exact);
        let done = if k == 0 { &mut legend_done.0 } else { &mut legend_done.1 };
        if !*done {
            *done = true;
            let lab = if *exact {
                "S14 value ± 1σ (same set-up)"
            } else {
                "S14 value ± 1σ (paper scale, not like for like)"
            };
            s.label(lab).legend(move |(x, y)| Circle::new((x + 9, y), 5, style.filled()));
        }
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, 13)?;
    Ok(())
}

// ------------------------------------------------------------------------------------------ 2

/// Penetration depth against time for every run and engine, with recorded cross-code series and
/// the paper's final depths where they describe a run.
pub fn depth(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1000, 520);
    let stem = "fig-depth";
    let title = "Projectile penetration depth against time";
    let has_data = inp.runs.iter().any(|r| !r.series.is_empty());
    let xseries: Vec<&Reference> = inp
        .references
        .entries()
        .filter(|r| r.series.as_ref().is_some_and(|s| s.column == "depth_mm") && r.file != "this validation")
        .filter(|r| inp.runs.iter().any(|x| r.setup.fit(&x.case) != Fit::None))
        .collect();
    let finals: Vec<(&Reference, bool)> = inp
        .references
        .entries()
        .filter(|r| r.quantity == Quantity::PenetrationDepthFinal && r.value.is_some() && r.kind != Kind::CrossCode)
        .filter_map(|r| {
            let f = inp
                .runs
                .iter()
                .map(|x| r.setup.fit(&x.case))
                .filter(|f| *f != Fit::None)
                .min_by_key(|f| *f != Fit::Exact)?;
            Some((r, f == Fit::Exact))
        })
        .collect();
    let tmax = inp.runs.iter().flat_map(|r| r.series.last().map(|s| s.t_s)).fold(1e-3, f64::max) * 1e3;
    let dmax = inp
        .runs
        .iter()
        .flat_map(|r| r.series.iter().map(|s| s.depth_mm))
        .chain(finals.iter().filter_map(|f| f.0.value))
        .fold(1.0, f64::max)
        * 1.12;
    let dmin = inp.runs.iter().flat_map(|r| r.series.iter().map(|s| s.depth_mm)).fold(0.0, f64::min) - 1.0;
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no run has a series.csv".into()]);
        }
        let mut chart = ChartBuilder::on(root)
            .caption(title, font(20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..tmax, dmin..dmax)?;
        chart
            .configure_mesh()
            .x_desc("time after start (ms)")
            .y_desc("depth of the tip below the initial surface (mm)")
            .label_style(font(14))
            .axis_desc_style(font(15))
            .draw()?;
        for (k, r) in inp.runs.iter().enumerate() {
            let c = color(k);
            let pts: Vec<(f64, f64)> = r.series.iter().map(|s| (s.t_s * 1e3, s.depth_mm)).collect();
            let label = format!("{} [{}]", r.case.name, r.engine);
            if r.engine == "native" {
                chart
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))?
                    .label(label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            } else {
                chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))?
                    .label(label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(1)));
            }
        }
        for (k, r) in xseries.iter().enumerate() {
            let s = r.series.as_ref().expect("filtered");
            // The colour of the run it is recorded for, dashed.
            let c = inp
                .runs
                .iter()
                .position(|x| r.setup.fit(&x.case) != Fit::None && x.engine == "native")
                .map_or(color(inp.runs.len() + k), color);
            let case = r.setup.case.as_ref().map(Match::display).unwrap_or_default();
            let pts: Vec<(f64, f64)> = s.t_s.iter().zip(&s.value).map(|(t, v)| (t * 1e3, *v)).collect();
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))?
                .label(format!("{case} [{}, recorded]", r.engine.clone().unwrap_or_default()))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(1)));
        }
        for (r, exact) in &finals {
            let v = r.value.expect("filtered");
            let c = if *exact { PAPER } else { GREY };
            chart
                .draw_series(DashedLineSeries::new(vec![(0.0, v), (tmax, v)], 4, 4, c.stroke_width(1)))?
                .label(format!(
                    "S14 final depth {v} mm, {}{}",
                    r.setup.model.as_ref().map(Match::display).unwrap_or_default(),
                    if *exact { "" } else { " (paper scale)" }
                ))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(1)));
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft, 13)?;
        Ok(())
    })?;
    let engines: Vec<&str> = {
        let mut e: Vec<&str> = inp.runs.iter().map(|r| r.engine.as_str()).collect();
        e.sort();
        e.dedup();
        e
    };
    let caption = format!(
        "Depth of the projectile tip below the initial surface for every run (engines: {}; solid native, dashed other engines). {} recorded cross-code series{}. Dashed horizontal lines: the paper's final depths (15-mm sphere into 3-mm beads, free sphere 66.22 mm and shell 65.31 mm) when a run of that projectile is in the suite.",
        engines.join(", "),
        xseries.len(),
        if xseries.is_empty() { " (none recorded for these cases)" } else { "" }
    );
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

// ------------------------------------------------------------------------------------------ 3

fn single_value(m: &Option<Match>) -> Option<f64> {
    match m {
        Some(Match::One(Scalar::Number(v))) => Some(*v),
        _ => None,
    }
}

fn ps_value(m: &Option<Match>, f: fn(&crate::case::presets::ParameterSet) -> f64) -> Option<f64> {
    match m {
        Some(Match::One(Scalar::Text(t))) => crate::case::presets::parameter_set(t).map(|p| f(&p)),
        _ => None,
    }
}

/// Ejected mass against μ_s and against ε_n: every run, and every paper value whose set-up fixes
/// μ_s and ε_n (Table 2, the PS2 scatter means).
pub fn sweeps(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1000, 460);
    let stem = "fig-sweeps";
    let title = "Ejected mass against μ_s and ε_n";
    let paper: Vec<(f64, f64, f64, f64, String)> = inp
        .references
        .entries()
        .filter(|r| r.quantity == Quantity::EjectedMass && r.value.is_some())
        .filter_map(|r| {
            let mu = single_value(&r.setup.mu_s).or_else(|| ps_value(&r.setup.material, |p| p.mu_s))?;
            let en = single_value(&r.setup.eps_n).or_else(|| ps_value(&r.setup.material, |p| p.eps_n))?;
            Some((mu, en, r.value?, r.uncertainty.as_ref().map_or(0.0, |u| u.sigma), r.id.clone()))
        })
        .collect();
    let mut distinct_mu: Vec<String> = inp.runs.iter().map(|r| format!("{}", r.case.materials.grain.mu_s)).collect();
    distinct_mu.sort();
    distinct_mu.dedup();
    let mut distinct_en: Vec<String> = inp.runs.iter().map(|r| format!("{}", r.case.materials.grain.eps_n)).collect();
    distinct_en.sort();
    distinct_en.dedup();
    let has_data = !inp.runs.is_empty();
    let ymax =
        inp.runs.iter().map(|r| r.result.ejected_mass_g).chain(paper.iter().map(|p| p.2 + p.3)).fold(1.0, f64::max)
            * 1.15;
    let mut projs: Vec<String> =
        inp.runs.iter().map(|r| format!("{} {}", r.case.projectile.name, bed_label(&r.case))).collect();
    projs.sort();
    projs.dedup();
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no runs in this suite".into()]);
        }
        let panels = root.split_evenly((1, 2));
        for (pi, panel) in panels.iter().enumerate() {
            let (xname, lo, hi) =
                if pi == 0 { ("static friction μ_s", 0.0, 0.55) } else { ("normal restitution ε_n", 0.0, 1.05) };
            let mut chart = ChartBuilder::on(panel)
                .caption(format!("ejected mass vs {}", if pi == 0 { "μ_s" } else { "ε_n" }), font(17))
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(55)
                .build_cartesian_2d(lo..hi, 0.0..ymax)?;
            chart
                .configure_mesh()
                .x_desc(xname)
                .y_desc("ejected mass (g)")
                .label_style(font(13))
                .axis_desc_style(font(14))
                .draw()?;
            let x_of = |r: &RunData| if pi == 0 { r.case.materials.grain.mu_s } else { r.case.materials.grain.eps_n };
            for (k, p) in projs.iter().enumerate() {
                let c = color(k);
                let mut pts: Vec<(f64, f64)> = inp
                    .runs
                    .iter()
                    .filter(|r| &format!("{} {}", r.case.projectile.name, bed_label(&r.case)) == p)
                    .map(|r| (x_of(r), r.result.ejected_mass_g))
                    .collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                chart
                    .draw_series(pts.iter().map(|&(x, y)| Circle::new((x, y), 5, c.filled())))?
                    .label(p.clone())
                    .legend(move |(x, y)| Circle::new((x + 9, y), 5, c.filled()));
                if pts.len() > 1 {
                    chart.draw_series(LineSeries::new(pts, c.mix(0.5).stroke_width(1)))?;
                }
            }
            if !paper.is_empty() {
                let s = chart.draw_series(paper.iter().map(|p| {
                    let x = if pi == 0 { p.0 } else { p.1 };
                    ErrorBar::new_vertical(x, p.2 - p.3, p.2, p.2 + p.3, PAPER.stroke_width(1), 8)
                }))?;
                s.label("S14 values (paper scale; Table 2 and the PS2 scatter means)")
                    .legend(|(x, y)| TriangleMarker::new((x + 9, y), 5, PAPER.filled()));
                chart.draw_series(paper.iter().map(|p| {
                    let x = if pi == 0 { p.0 } else { p.1 };
                    TriangleMarker::new((x, p.2), 5, PAPER.filled())
                }))?;
            }
            let single = if pi == 0 { distinct_mu.len() < 2 } else { distinct_en.len() < 2 };
            if single {
                let (w, _) = panel.dim_in_pixel();
                panel.draw(&Text::new(
                    format!(
                        "no sweep in this suite: every run has {} = {}",
                        if pi == 0 { "μ_s" } else { "ε_n" },
                        if pi == 0 { &distinct_mu[0] } else { &distinct_en[0] }
                    ),
                    (w as i32 / 2, 48),
                    font(13).color(&RGBColor(180, 60, 20)).pos(Pos::new(HPos::Center, VPos::Top)),
                ))?;
            }
            legend(&mut chart, SeriesLabelPosition::LowerLeft, 12)?;
        }
        Ok(())
    })?;
    let caption = format!(
        "Ejected mass of each run against the grain–grain μ_s (left) and ε_n (right), one colour per projectile and bed; runs that differ only in that parameter are joined. Black: the {} S14 values whose set-up fixes both parameters (Table 2 at μ_s = 0.1, ε_n = 0.2; the PS2 scatter means ± 1σ at μ_s = 0.09, ε_n = 0.95), at paper scale. The paper's sweep figure (f:dMuS) is not available as numbers.{}",
        paper.len(),
        if distinct_mu.len() < 2 && distinct_en.len() < 2 {
            " This suite has no sweep: the trend checks need `ejecta validate paper` or a sweep suite."
        } else {
            ""
        }
    );
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

// ------------------------------------------------------------------------------------------ 4

/// Native against the other engines: one point per case and metric from the cross-code verdicts.
pub fn parity(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1000, 460);
    let stem = "fig-parity";
    let title = "Cross-code parity: native against LIGGGHTS and YADE";
    let pts: Vec<(String, String, f64, f64, bool, bool)> = inp
        .evaluation
        .verdicts
        .iter()
        .filter(|v| v.category == Category::CrossCode && v.engine == "native")
        .filter(|v| v.reference.is_some() && v.measured.is_some())
        .filter(|v| !v.tolerance.starts_with("band"))
        // Realised restitution has its own figure (fig-restitution).
        .filter(|v| inp.references.get(&v.reference_id).is_none_or(|r| r.quantity != Quantity::RealisedRestitution))
        .map(|v| {
            let eng = inp.references.get(&v.reference_id).and_then(|r| r.engine.clone()).unwrap_or_default();
            (
                v.quantity.clone(),
                eng,
                v.reference.unwrap_or(f64::NAN),
                v.measured.unwrap_or(f64::NAN),
                v.within,
                v.gated,
            )
        })
        .collect();
    let has_data = !pts.is_empty();
    let mut quantities: Vec<String> = pts.iter().map(|p| p.0.clone()).collect();
    quantities.sort();
    quantities.dedup();
    let n_files =
        inp.references.files.iter().filter(|f| f.references.iter().any(|r| r.kind == Kind::CrossCode)).count();
    render!(dir, stem, size, |root| {
        if !has_data {
            let why = if n_files == 0 {
                vec![
                    "No cross-code values recorded: reference/cross-code/ has no *.toml files.".to_string(),
                    "`ejecta validate --engines native,liggghts,yade --record-cross-code FILE` records them; the cross-code gates then apply.".to_string(),
                ]
            } else {
                vec![format!("{n_files} cross-code files loaded, but none records a case of this suite.")]
            };
            return no_data(root, title, &why);
        }
        let panels = root.split_evenly((1, quantities.len()));
        for (panel, q) in panels.iter().zip(&quantities) {
            let sel: Vec<&(String, String, f64, f64, bool, bool)> = pts.iter().filter(|p| &p.0 == q).collect();
            let hi = sel.iter().map(|p| p.2.max(p.3)).fold(1e-9, f64::max) * 1.15;
            let mut chart = ChartBuilder::on(panel)
                .caption(q.clone(), font(16))
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(55)
                .build_cartesian_2d(0.0..hi, 0.0..hi)?;
            chart
                .configure_mesh()
                .x_desc("other engine")
                .y_desc("native")
                .label_style(font(12))
                .axis_desc_style(font(13))
                .draw()?;
            chart.draw_series(LineSeries::new(vec![(0.0, 0.0), (hi, hi)], GREY.stroke_width(1)))?;
            let mut engines: Vec<&String> = sel.iter().map(|p| &p.1).collect();
            engines.sort();
            engines.dedup();
            for (k, e) in engines.iter().enumerate() {
                let c = color(k);
                chart
                    .draw_series(sel.iter().filter(|p| &p.1 == *e).map(|p| {
                        match (p.5, p.4) {
                            (true, true) => Circle::new((p.2, p.3), 6, c.filled()),
                            (true, false) => Circle::new((p.2, p.3), 6, RED.stroke_width(2)),
                            // Informational (conventions differ, other bed, stale record).
                            (false, _) => Circle::new((p.2, p.3), 6, c.stroke_width(2)),
                        }
                    }))?
                    .label((*e).clone())
                    .legend(move |(x, y)| Circle::new((x + 9, y), 5, c.filled()));
            }
            legend(&mut chart, SeriesLabelPosition::UpperLeft, 12)?;
        }
        Ok(())
    })?;
    let caption = if has_data {
        format!(
            "Each point is one case and metric: the native value against the recorded value of the other engine on the same case and bed; the grey line is equality. Filled: gated comparisons within tolerance; open red: gated comparisons outside tolerance; open in the engine colour: informational comparisons (different contact conventions, another bed or a stale record), whatever their gap. {} points.",
            pts.len()
        )
    } else {
        "No cross-code values for this suite: the figure says so instead of staying empty.".to_string()
    };
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

// ------------------------------------------------------------------------------------------ 5

fn viridis(t: f64) -> RGBColor {
    const C: [(f64, f64, f64); 6] = [
        (68.0, 1.0, 84.0),
        (65.0, 68.0, 135.0),
        (42.0, 120.0, 142.0),
        (34.0, 168.0, 132.0),
        (122.0, 209.0, 81.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * (C.len() - 1) as f64;
    let k = (t.floor() as usize).min(C.len() - 2);
    let w = t - k as f64;
    let l = |a: f64, b: f64| (a + w * (b - a)).round() as u8;
    RGBColor(l(C[k].0, C[k + 1].0), l(C[k].1, C[k + 1].1), l(C[k].2, C[k + 1].2))
}

/// Grains of a snapshot that cut the plane y = y0: (id, x, z, radius of the cut circle), m.
fn section(p: &crate::engine::Particles, y0: f64) -> Vec<(u32, f64, f64, f64)> {
    (0..p.len())
        .filter_map(|i| {
            let dy = p.pos[i].y - y0;
            let r = p.radius[i];
            (dy.abs() < r).then(|| (p.id[i], p.pos[i].x, p.pos[i].z, (r * r - dy * dy).sqrt()))
        })
        .collect()
}

fn read_snapshot(path: &Path) -> Option<crate::engine::Particles> {
    let text = std::fs::read_to_string(path).ok()?;
    crate::bed::parse_grains_csv(&text, path).ok()
}

/// Outline of the projectile (x, z in mm) with its tip at (x0, z0) mm.
fn projectile_outline(run: &RunData, x0: f64, z0: f64) -> Vec<(f64, f64)> {
    let p = &run.case.projectile;
    let r = p.radius * 1e3;
    let name = p.name.as_str();
    if let Some(rs) = p.sphere_radius {
        let rs = rs * 1e3;
        return (0..=48)
            .map(|k| {
                let a = k as f64 / 48.0 * std::f64::consts::TAU;
                (x0 + rs * a.sin(), z0 + rs - rs * a.cos())
            })
            .collect();
    }
    if let Some(angle) = name.strip_prefix("cone").and_then(|a| a.parse::<f64>().ok()) {
        let h = r / (angle.to_radians() / 2.0).tan();
        return vec![(x0, z0), (x0 - r, z0 + h), (x0 + r, z0 + h), (x0, z0)];
    }
    vec![(x0 - r, z0), (x0 + r, z0), (x0 + r, z0 + 1.0), (x0 - r, z0 + 1.0), (x0 - r, z0)]
}

/// Vertical cross-section of the bed through the impact axis: before, at the intermediate
/// snapshots, and after; every grain coloured by its displacement from the start (log scale).
pub fn bed_section(dir: &Path, run: &RunData, stem: &str) -> Result<Figure, String> {
    let snaps = run.dir.join("snapshots");
    let initial = read_snapshot(&snaps.join("initial.csv"));
    let fin = read_snapshot(&snaps.join("final.csv"));
    let mut mids: Vec<(f64, crate::engine::Particles)> = run
        .case
        .run
        .snapshot_times
        .iter()
        .filter(|t| **t > 0.0)
        .filter_map(|t| read_snapshot(&snaps.join(format!("t{t:.6}.csv"))).map(|p| (*t, p)))
        .collect();
    mids.truncate(2);
    let title = format!("Bed cross-section through the impact axis: {} [{}]", run.case.name, run.engine);
    let c = &run.case;
    let (rc, hc) = (c.bed.container_radius * 1e3, c.bed.container_height * 1e3);
    let y0 = c.impact_point[1];
    let x_lo = -rc - 0.15 * rc - 5.0;
    let x_hi = rc + 0.15 * rc + 5.0;
    let z_lo = -3.0;
    let z_hi = hc + 0.3 * rc + 10.0;
    let n_panels = 2 + mids.len();
    let panel_w = 430u32;
    let plot_w = panel_w as f64 - 70.0;
    let panel_h = (plot_w * (z_hi - z_lo) / (x_hi - x_lo) + 80.0) as u32;
    let size = (panel_w * n_panels as u32 + 110, panel_h + 40);
    let has_data = initial.is_some() && fin.is_some();
    // Displacement by id (mm) at each panel's time.
    let init_pos: std::collections::HashMap<u32, glam::DVec3> =
        initial.as_ref().map(|p| (0..p.len()).map(|i| (p.id[i], p.pos[i])).collect()).unwrap_or_default();
    let disp = |p: &crate::engine::Particles| -> std::collections::HashMap<u32, f64> {
        (0..p.len())
            .map(|i| (p.id[i], init_pos.get(&p.id[i]).map_or(0.0, |x0| (p.pos[i] - *x0).length() * 1e3)))
            .collect()
    };
    let final_disp = fin.as_ref().map(disp).unwrap_or_default();
    let dmax = final_disp.values().cloned().fold(1.0, f64::max);
    let dfloor = 0.05f64;
    let tnorm = move |d: f64| ((d.max(dfloor) / dfloor).ln() / (dmax / dfloor).ln()).clamp(0.0, 1.0);
    let tip_final = run.series.last().map(|s| s.tip_z_m * 1e3);
    let tip_at = |t: f64| -> Option<f64> {
        let ts: Vec<f64> = run.series.iter().map(|s| s.t_s).collect();
        let zs: Vec<f64> = run.series.iter().map(|s| s.tip_z_m * 1e3).collect();
        crate::compare::interpolate(&ts, &zs, t)
    };
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, &title, &[format!("{} has no initial.csv and final.csv snapshots", snaps.display())]);
        }
        let root = root.titled(&title, font(18))?;
        let (main, bar) = root.split_horizontally(panel_w * n_panels as u32);
        let panels = main.split_evenly((1, n_panels));
        let mut frames: Vec<(String, &crate::engine::Particles, bool, Option<f64>)> = Vec::new();
        let (p0, p1) = (initial.as_ref().expect("has data"), fin.as_ref().expect("has data"));
        frames.push(("before (coloured by final displacement)".into(), p0, true, tip_at(0.0)));
        for (t, p) in &mids {
            frames.push((format!("t = {} ms", fmt_num(t * 1e3)), p, false, tip_at(*t)));
        }
        frames.push((format!("after (t = {} ms)", fmt_num(run.result.sim_time_s * 1e3)), p1, false, tip_final));
        for (panel, (label, p, colour_by_final, tip)) in panels.iter().zip(&frames) {
            let mut chart = ChartBuilder::on(panel)
                .caption(label.clone(), font(15))
                .margin(6)
                .x_label_area_size(32)
                .y_label_area_size(44)
                .build_cartesian_2d(x_lo..x_hi, z_lo..z_hi)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("x (mm)")
                .y_desc("z (mm)")
                .label_style(font(12))
                .axis_desc_style(font(12))
                .draw()?;
            let px_per_mm = {
                let a = chart.backend_coord(&(0.0, 0.0));
                let b = chart.backend_coord(&(10.0, 0.0));
                (b.0 - a.0) as f64 / 10.0
            };
            let d_now = if *colour_by_final { final_disp.clone() } else { disp(p) };
            let mut cut: Vec<(u32, f64, f64, f64)> = section(p, y0)
                .into_iter()
                .filter(|&(_, x, z, r)| {
                    let (x, z, r) = (x * 1e3, z * 1e3, r * 1e3);
                    x - r >= x_lo && x + r <= x_hi && z - r >= z_lo && z + r <= z_hi
                })
                .collect();
            // Draw slow grains first so that moving ones stay visible on top.
            cut.sort_by(|a, b| d_now.get(&a.0).unwrap_or(&0.0).total_cmp(d_now.get(&b.0).unwrap_or(&0.0)));
            chart.draw_series(cut.iter().map(|&(id, x, z, r)| {
                let col = viridis(tnorm(*d_now.get(&id).unwrap_or(&0.0)));
                Circle::new((x * 1e3, z * 1e3), ((r * 1e3 * px_per_mm).round() as i32).max(1), col.filled())
            }))?;
            // Container walls, floor and rim.
            let wall = BLACK.stroke_width(2);
            chart.draw_series(LineSeries::new(vec![(-rc, hc), (-rc, 0.0), (rc, 0.0), (rc, hc)], wall))?;
            chart.draw_series(LineSeries::new(vec![(x_lo, 0.0), (x_hi, 0.0)], GREY.stroke_width(1)))?;
            if let Some(z) = tip {
                let outline = projectile_outline(run, c.impact_point[0] * 1e3, *z);
                chart.draw_series(std::iter::once(Polygon::new(
                    outline.clone(),
                    RGBColor(200, 40, 40).mix(0.85).filled(),
                )))?;
                chart.draw_series(LineSeries::new(outline, RGBColor(120, 0, 0).stroke_width(1)))?;
            }
        }
        // Colour bar (log scale).
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(60)
            .margin_bottom(60)
            .margin_right(8)
            .y_label_area_size(52)
            .caption("|Δx| (mm)", font(13))
            .build_cartesian_2d(0.0..1.0, (dfloor..dmax).log_scale())?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .label_style(font(12))
            .y_label_formatter(&|v: &f64| format!("{}", (v * 1e4).round() / 1e4))
            .draw()?;
        let n = 120;
        cb.draw_series((0..n).map(|k| {
            let a = dfloor * (dmax / dfloor).powf(k as f64 / n as f64);
            let b = dfloor * (dmax / dfloor).powf((k + 1) as f64 / n as f64);
            Rectangle::new([(0.0, a), (1.0, b)], viridis((k as f64 + 0.5) / n as f64).filled())
        }))?;
        Ok(())
    })?;
    let caption = format!(
        "Grains whose spheres cut the vertical plane y = {:.2} mm through the impact point, drawn as the circles they cut; colour = displacement from the initial position (log scale, {} mm floor, max {} mm); black: container wall and floor (the floor continues outside as the lab floor); red: projectile at its position at that time. The 'before' panel is coloured by each grain's final displacement to show where the moved material came from{}.",
        y0 * 1e3,
        dfloor,
        fmt_num(dmax),
        if mids.is_empty() { "" } else { "; the middle panels show the ejecta curtain in flight" }
    );
    Ok(Figure { stem: stem.to_string(), title, caption, size, has_data })
}

// ------------------------------------------------------------------------------------------ 6

/// Realised against nominal restitution per engine (head-on contacts).
pub fn restitution(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (760, 400);
    let stem = "fig-restitution";
    let title = "Realised head-on restitution per engine";
    let rows = super::restitution_rows(inp);
    let has_data = !rows.is_empty();
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no engine measured its realised restitution".into()]);
        }
        let err: Vec<f64> = rows.iter().map(|r| (r.realised / r.nominal - 1.0) * 100.0).collect();
        let lim = err.iter().map(|e| e.abs()).fold(0.5, f64::max) * 1.3;
        let mut chart = ChartBuilder::on(root)
            .caption(title, font(18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.05, -lim..lim)?;
        chart
            .configure_mesh()
            .x_desc("nominal ε_n")
            .y_desc("realised / nominal − 1 (%)")
            .y_label_formatter(&|v: &f64| format!("{:.2}", if v.abs() < 1e-9 { 0.0 } else { *v }))
            .label_style(font(13))
            .axis_desc_style(font(14))
            .draw()?;
        chart.draw_series(LineSeries::new(vec![(0.0, 0.0), (1.05, 0.0)], GREY.stroke_width(1)))?;
        let mut engines: Vec<&str> = rows.iter().map(|r| r.engine.as_str()).collect();
        engines.sort();
        engines.dedup();
        let pairs = ["grain-grain", "grain-wall", "grain-projectile"];
        for (k, e) in engines.iter().enumerate() {
            let c = color(k);
            for (pi, pair) in pairs.iter().enumerate() {
                let pts: Vec<(f64, f64)> = rows
                    .iter()
                    .zip(&err)
                    .filter(|(r, _)| r.engine == *e && r.pair == *pair)
                    .map(|(r, d)| (r.nominal + 0.012 * (k as f64 - 0.5 * (engines.len() - 1) as f64), *d))
                    .collect();
                if pts.is_empty() {
                    continue;
                }
                let label = format!("{e}, {pair}");
                match pi {
                    0 => {
                        chart
                            .draw_series(pts.iter().map(|&p| Circle::new(p, 6, c.filled())))?
                            .label(label)
                            .legend(move |(x, y)| Circle::new((x + 9, y), 5, c.filled()));
                    }
                    1 => {
                        chart
                            .draw_series(pts.iter().map(|&p| TriangleMarker::new(p, 7, c.filled())))?
                            .label(label)
                            .legend(move |(x, y)| TriangleMarker::new((x + 9, y), 6, c.filled()));
                    }
                    _ => {
                        chart
                            .draw_series(pts.iter().map(|&p| Cross::new(p, 6, c.stroke_width(2))))?
                            .label(label)
                            .legend(move |(x, y)| Cross::new((x + 9, y), 5, c.stroke_width(2)));
                    }
                }
            }
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight, 12)?;
        Ok(())
    })?;
    let mut engines: Vec<&str> = rows.iter().map(|r| r.engine.as_str()).collect();
    engines.sort();
    engines.dedup();
    let caption = format!(
        "Relative error of the realised normal restitution against the nominal ε_n, per engine (colour) and material pair (marker), from a head-on binary collision at the impact speed with each case's constants (k_n, damping, time step), as `ejecta calibrate` measures it. Engines: {}.",
        engines.join(", ")
    );
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

// ------------------------------------------------------------------------------------------ 7

/// One statistical comparison drawn by [`scatter`]: the runs' values, their mean ± σ and the
/// paper's mean ± σ.
struct ScatterPanel {
    title: String,
    quantity: String,
    /// The runs are an analogue of the reference's set-up (another bed or k_n).
    analogue: bool,
    unit: String,
    values: Vec<f64>,
    reference: (f64, f64),
    reference_text: String,
    /// Short name of the reference on the axis: `S14` for the paper's entries.
    ref_label: String,
    test: String,
    outcome: String,
}

/// Whether a verdict is a statistical test of several runs against a published mean ± σ.
fn is_statistical(v: &crate::compare::Verdict) -> bool {
    v.statistical && v.cases.len() >= 2
}

/// Impact-point scatters (several runs tested against a published mean ± σ, e.g. S14's 9 impact
/// points): each run's value, their mean ± 1σ and the paper's mean ± 1σ, with the test's
/// statistics and p-values. `None` when the validation has no such test.
pub fn scatter(dir: &Path, inp: &ReportInput) -> Result<Option<Figure>, String> {
    let mut panels = Vec::new();
    for v in inp.evaluation.verdicts.iter().filter(|v| is_statistical(v)) {
        let Some(r) = inp.references.get(&v.reference_id) else { continue };
        let (Some(mu), Some(u)) = (r.value, r.uncertainty.as_ref()) else { continue };
        let values: Vec<f64> = v
            .cases
            .iter()
            .filter_map(|c| inp.runs.iter().find(|x| &x.case.name == c && x.engine == v.engine))
            .filter_map(|x| crate::compare::measure(x, r.quantity, r.at_time_s).ok())
            .collect();
        if values.len() < 2 {
            continue;
        }
        panels.push(ScatterPanel {
            title: format!("{}, {} runs [{}] against {}", v.quantity, values.len(), v.engine, v.reference_id),
            quantity: v.quantity.clone(),
            analogue: v.fit == Fit::Analogue,
            unit: v.unit.clone(),
            values,
            reference: (mu, u.sigma),
            reference_text: v.reference_text.clone(),
            ref_label: if r.id.starts_with("s14.") { "S14".into() } else { "reference".into() },
            test: v.detail.find("Welch").map_or(v.detail.as_str(), |k| &v.detail[k..]).to_string(),
            outcome: v.outcome_label().to_string(),
        });
    }
    if panels.is_empty() {
        return Ok(None);
    }
    let stem = "fig-scatter";
    let title = "Runs tested as a sample against a published mean";
    let cols = panels.len().min(2);
    let rows = panels.len().div_ceil(cols);
    let size = (600 * cols as u32, 40 + 500 * rows as u32);
    render!(dir, stem, size, |root| {
        let areas = titled(root, title)?.split_evenly((rows, cols));
        for (p, area) in panels.iter().zip(areas.iter()) {
            scatter_panel(area, p)?;
        }
        Ok(())
    })?;
    let caption = format!(
        "Runs that match one published mean ± σ and differ only in the impact point (e.g. S14's 9 impact points) are tested as one sample; runs in other contact conventions, parameter sets or engines are samples of their own, each in its own panel. Dots: the value of each run; blue: their mean ± 1σ (sample standard deviation); black: the reference's mean ± 1σ over its own runs (S14: the paper's). Below each panel: the statistical test of the runs against it (Welch's t on the means, the F-test on the variances, two-sided p-values) and its outcome. {} test{} drawn.",
        panels.len(),
        if panels.len() == 1 { "" } else { "s" }
    );
    Ok(Some(Figure { stem: stem.into(), title: title.into(), caption, size, has_data: true }))
}

fn scatter_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, p: &ScatterPanel) -> DrawResult<DB> {
    let s = crate::compare::stats::Sample::of(&p.values);
    let (mu, sigma) = p.reference;
    let n = p.values.len();
    let lo = p.values.iter().copied().chain([s.mean - s.sd, mu - sigma]).fold(f64::INFINITY, f64::min);
    let hi = p.values.iter().copied().chain([s.mean + s.sd, mu + sigma]).fold(f64::NEG_INFINITY, f64::max);
    let pad = 0.15 * (hi - lo).max(1e-9);
    let lines: Vec<&str> = p.test.split("; ").collect();
    let (area, foot) = area.split_vertically(area.dim_in_pixel().1 as i32 - 30 - 17 * lines.len() as i32);
    let mut chart = ChartBuilder::on(&area)
        .caption(&p.title, font(13))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(0.3f64..(n as f64 + 2.7), (lo - pad)..(hi + pad))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n + 3)
        .x_label_formatter(&|x: &f64| {
            let k = x.round();
            if (x - k).abs() > 1e-6 || k < 1.0 {
                String::new()
            } else if (k as usize) <= n {
                format!("{k}")
            } else if k as usize == n + 1 {
                "mean".into()
            } else if k as usize == n + 2 {
                p.ref_label.clone()
            } else {
                String::new()
            }
        })
        .x_desc("run")
        .y_desc(if p.unit == "1" { p.quantity.clone() } else { format!("{} ({})", p.quantity, p.unit) })
        .label_style(font(13))
        .axis_desc_style(font(14))
        .draw()?;
    let blue = color(0);
    chart.draw_series(p.values.iter().enumerate().map(|(k, v)| Circle::new(((k + 1) as f64, *v), 4, blue.filled())))?;
    let xm = n as f64 + 1.0;
    chart.draw_series(std::iter::once(ErrorBar::new_vertical(
        xm,
        s.mean - s.sd,
        s.mean,
        s.mean + s.sd,
        blue.stroke_width(2),
        12,
    )))?;
    chart.draw_series(std::iter::once(Circle::new((xm, s.mean), 5, blue.filled())))?;
    let xp = n as f64 + 2.0;
    chart.draw_series(std::iter::once(ErrorBar::new_vertical(
        xp,
        mu - sigma,
        mu,
        mu + sigma,
        PAPER.stroke_width(2),
        12,
    )))?;
    chart.draw_series(std::iter::once(Circle::new((xp, mu), 5, PAPER.filled())))?;
    let (w, _) = foot.dim_in_pixel();
    let unit = if p.unit == "1" { String::new() } else { format!(" {}", p.unit) };
    foot.draw(&Text::new(
        format!(
            "runs {} ± {}{unit} (n = {n}); {} {}{}",
            fmt_num(s.mean),
            fmt_num(s.sd),
            p.ref_label,
            p.reference_text,
            if p.analogue { " — an analogue, for orientation" } else { "" }
        ),
        (w as i32 / 2, 10),
        font(12).pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    for (k, l) in lines.iter().enumerate() {
        let last = k + 1 == lines.len();
        foot.draw(&Text::new(
            if last { format!("{l} → {}", p.outcome) } else { l.to_string() },
            (w as i32 / 2, 28 + 17 * k as i32),
            font(11).color(&GREY).pos(Pos::new(HPos::Center, VPos::Center)),
        ))?;
    }
    Ok(())
}

// ------------------------------------------------------------------------------------------ 6

/// The group of a run in the time-history, crater and ejecta figures: projectile, bed, parameter
/// set, engine and conventions. Runs that differ only in the impact point (a scatter) share one.
fn run_group(r: &RunData) -> String {
    format!("{} {}, {}", r.case.projectile.name, bed_label(&r.case), mass_series(&r.case, &r.engine))
}

/// The runs grouped by [`run_group`], in order of first appearance.
fn run_groups(runs: &[RunData]) -> Vec<(String, Vec<&RunData>)> {
    let mut groups: Vec<(String, Vec<&RunData>)> = Vec::new();
    for r in runs {
        let g = run_group(r);
        match groups.iter_mut().find(|(name, _)| *name == g) {
            Some((_, v)) => v.push(r),
            None => groups.push((g, vec![r])),
        }
    }
    groups
}

fn runs_label(n: usize) -> String {
    if n == 1 { "1 run".into() } else { format!("{n} runs") }
}

/// Ejected mass and penetration depth against time (the layout of S14's figure of both against
/// time), one line per run, one colour per projectile, bed, parameter set and engine; the
/// paper's ejected masses of the runs' exact set-ups as dashed lines in the group's colour.
pub fn history(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1000, 900);
    let stem = "fig-history";
    let title = "Ejected mass and penetration depth against time";
    let has_data = inp.runs.iter().any(|r| !r.series.is_empty());
    let groups = run_groups(inp.runs);
    // The paper's ejected masses of set-ups that a group's run matches exactly, in its colour.
    let refs: Vec<(usize, f64, Option<f64>)> = inp
        .references
        .entries()
        .filter(|r| r.quantity == Quantity::EjectedMass && r.kind != Kind::CrossCode)
        .filter_map(|r| {
            let v = r.value?;
            let g = groups.iter().position(|(_, runs)| runs.iter().any(|x| r.setup.fit(&x.case) == Fit::Exact))?;
            Some((g, v, r.uncertainty.as_ref().map(|u| u.sigma)))
        })
        .collect();
    let tmax = inp.runs.iter().flat_map(|r| r.series.last().map(|s| s.t_s)).fold(1e-3, f64::max) * 1e3;
    let series_max = |f: fn(&crate::rundir::SeriesRow) -> f64| {
        inp.runs.iter().flat_map(|r| r.series.iter().map(f)).fold(1.0, f64::max)
    };
    let mmax =
        series_max(|s| s.ejected_g).max(refs.iter().map(|(_, v, s)| v + s.unwrap_or(0.0)).fold(0.0, f64::max)) * 1.1;
    let dmax = series_max(|s| s.depth_mm) * 1.1;
    let dmin = inp.runs.iter().flat_map(|r| r.series.iter().map(|s| s.depth_mm)).fold(0.0, f64::min) - 1.0;
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no run has a series.csv".into()]);
        }
        let body = titled(root, title)?;
        let (top, bottom) = body.split_vertically(body.dim_in_pixel().1 / 2);
        let panels: [(&DrawingArea<_, Shift>, &str, f64, f64); 2] = [
            (&top, "ejected mass, paper criterion (g)", 0.0, mmax),
            (&bottom, "depth of the tip below the initial surface (mm)", dmin, dmax),
        ];
        for (p, (area, ydesc, lo, hi)) in panels.iter().enumerate() {
            let mut chart = ChartBuilder::on(*area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..tmax, *lo..*hi)?;
            chart
                .configure_mesh()
                .x_desc("time after start (ms)")
                .y_desc(*ydesc)
                .label_style(font(14))
                .axis_desc_style(font(15))
                .draw()?;
            for (g, (name, runs)) in groups.iter().enumerate() {
                let c = color(g);
                let width = if runs.len() > 3 { 1 } else { 2 };
                for (k, r) in runs.iter().enumerate() {
                    let pts: Vec<(f64, f64)> =
                        r.series.iter().map(|s| (s.t_s * 1e3, if p == 0 { s.ejected_g } else { s.depth_mm })).collect();
                    let drawn = if r.engine == "native" {
                        chart.draw_series(LineSeries::new(pts, c.stroke_width(width)))?
                    } else {
                        chart.draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(width)))?
                    };
                    if k == 0 && p == 0 {
                        drawn
                            .label(format!("{name} ({})", runs_label(runs.len())))
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
                    }
                }
            }
            if p == 0 {
                for (k, (g, v, sigma)) in refs.iter().enumerate() {
                    let c = color(*g);
                    if let Some(s) = sigma {
                        chart.draw_series(std::iter::once(Rectangle::new(
                            [(0.0, v - s), (tmax, v + s)],
                            c.mix(0.12).filled(),
                        )))?;
                    }
                    let line = chart.draw_series(DashedLineSeries::new(
                        vec![(0.0, *v), (tmax, *v)],
                        8,
                        5,
                        c.stroke_width(1),
                    ))?;
                    if k == 0 {
                        line.label("S14 ejected mass of the set-up (± 1σ band where stated)")
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PAPER.stroke_width(1)));
                    }
                }
                legend(&mut chart, SeriesLabelPosition::LowerRight, 13)?;
            }
        }
        Ok(())
    })?;
    let caption = format!(
        "Top: ejected mass by the paper's criterion (grains outside the container, and grains above its rim whose parabola lands outside) against time; bottom: depth of the projectile tip below the initial surface. One line per run (solid native, dashed other engines), one colour per projectile, bed, parameter set and engine ({} group{}; runs that differ only in the impact point share a colour). Dashed horizontal lines: the paper's ejected mass for a set-up a run matches exactly, with its ± 1σ band where the paper gives one.",
        groups.len(),
        if groups.len() == 1 { "" } else { "s" }
    );
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

/// Crater profiles: the change of the surface height against the distance from the impact axis
/// at the end of each run (result.json's `crater_profile_mm`), one colour per projectile, bed,
/// parameter set and engine.
pub fn crater(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1000, 520);
    let stem = "fig-crater";
    let title = "Crater profile at the end of the run";
    let has_data = inp.runs.iter().any(|r| !r.result.crater_profile_mm.is_empty());
    let groups = run_groups(inp.runs);
    let pts = || inp.runs.iter().flat_map(|r| r.result.crater_profile_mm.iter());
    let rmax = pts().map(|p| p[0]).fold(1.0, f64::max) + 2.5;
    let lo = pts().map(|p| p[1]).fold(0.0, f64::min) * 1.1 - 0.5;
    let hi = pts().map(|p| p[1]).fold(0.0, f64::max) * 1.1 + 1.0;
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no run has a crater profile".into()]);
        }
        let mut chart = ChartBuilder::on(root)
            .caption(title, font(20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..rmax, lo..hi)?;
        chart
            .configure_mesh()
            .x_desc("distance from the impact axis (mm)")
            .y_desc("surface height change (mm)")
            .label_style(font(14))
            .axis_desc_style(font(15))
            .draw()?;
        chart.draw_series(std::iter::once(PathElement::new(vec![(0.0, 0.0), (rmax, 0.0)], GREY.stroke_width(1))))?;
        for (g, (name, runs)) in groups.iter().enumerate() {
            let c = color(g);
            for (k, r) in runs.iter().enumerate() {
                let line: Vec<(f64, f64)> = r.result.crater_profile_mm.iter().map(|p| (p[0], p[1])).collect();
                let drawn = chart
                    .draw_series(LineSeries::new(line.clone(), c.stroke_width(if runs.len() > 3 { 1 } else { 2 })))?;
                if k == 0 {
                    drawn
                        .label(format!("{name} ({})", runs_label(runs.len())))
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
                }
                chart.draw_series(line.into_iter().map(|p| Circle::new(p, 2, c.filled())))?;
            }
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight, 13)?;
        Ok(())
    })?;
    let caption = "The top of the highest grain in each square column of the bed one grain diameter wide at the end of each run, averaged over the columns in each ring one grain diameter wide around the impact axis, minus the same ring's height before the impact (the grains present at the end, at their initial positions; negative: the crater, positive: its lip); one line per run, one colour per projectile, bed, parameter set and engine.".to_string();
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

/// Fractions of `values` in `bins` equal bins over [lo, hi) (values outside are left out of the
/// bins but not of the total).
fn histogram(values: &[f64], lo: f64, hi: f64, bins: usize) -> Vec<f64> {
    let mut h = vec![0.0; bins];
    let w = (hi - lo) / bins as f64;
    for v in values {
        let k = ((v - lo) / w).floor();
        if k >= 0.0 && (k as usize) < bins {
            h[k as usize] += 1.0;
        }
    }
    let n = values.len().max(1) as f64;
    h.iter().map(|c| c / n).collect()
}

/// Speed and angle distributions of the ejecta as they rise through the rim plane (result.json's
/// `ejecta.crossings`), the crossings of the runs of one projectile, bed, parameter set and
/// engine pooled.
pub fn ejecta(dir: &Path, inp: &ReportInput) -> Result<Figure, String> {
    let size = (1100, 520);
    let stem = "fig-ejecta";
    let title = "Ejecta speed and angle as they rise through the rim plane";
    let groups: Vec<(String, usize, Vec<f64>, Vec<f64>)> = run_groups(inp.runs)
        .into_iter()
        .map(|(name, runs)| {
            let cr = || runs.iter().flat_map(|r| r.result.ejecta.crossings.iter());
            (name, runs.len(), cr().map(|c| c.speed).collect(), cr().map(|c| c.angle_deg).collect())
        })
        .collect();
    let has_data = groups.iter().any(|g| !g.2.is_empty());
    let mut all: Vec<f64> = groups.iter().flat_map(|g| g.2.iter().copied()).collect();
    all.sort_by(f64::total_cmp);
    // The speed axis to the 99th percentile, so that a few fast grains do not squeeze the rest.
    let vmax = all.get((all.len() as f64 * 0.99) as usize).copied().unwrap_or(1.0).max(1e-3) * 1.05;
    let (vbins, abins) = (30, 18);
    let hists: Vec<(Vec<f64>, Vec<f64>)> =
        groups.iter().map(|g| (histogram(&g.2, 0.0, vmax, vbins), histogram(&g.3, 0.0, 90.0, abins))).collect();
    let fmax = hists.iter().flat_map(|(a, b)| a.iter().chain(b)).fold(0.01f64, |m, x| m.max(*x)) * 1.15;
    render!(dir, stem, size, |root| {
        if !has_data {
            return no_data(root, title, &["no run recorded a grain rising through the rim plane".into()]);
        }
        let body = titled(root, title)?;
        let (left, right) = body.split_horizontally(body.dim_in_pixel().0 / 2);
        for (p, area) in [left, right].iter().enumerate() {
            let (hi, bins, xdesc) =
                if p == 0 { (vmax, vbins, "speed (m/s)") } else { (90.0, abins, "angle above the horizontal (°)") };
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..hi, 0.0..fmax)?;
            chart
                .configure_mesh()
                .x_desc(xdesc)
                .y_desc("fraction of the crossings per bin")
                .label_style(font(13))
                .axis_desc_style(font(14))
                .draw()?;
            let w = hi / bins as f64;
            for (g, ((name, n_runs, speeds, angles), (hv, ha))) in groups.iter().zip(&hists).enumerate() {
                if speeds.is_empty() {
                    continue;
                }
                let c = color(g);
                let h = if p == 0 { hv } else { ha };
                // A step outline over the bins.
                let mut line = vec![(0.0, 0.0)];
                for (k, f) in h.iter().enumerate() {
                    line.push((k as f64 * w, *f));
                    line.push(((k + 1) as f64 * w, *f));
                }
                line.push((hi, 0.0));
                let med = crate::rundir::median(if p == 0 { speeds.clone() } else { angles.clone() });
                let drawn = chart.draw_series(LineSeries::new(line, c.stroke_width(2)))?;
                drawn
                    .label(format!(
                        "{name} ({}, {} crossings, median {})",
                        runs_label(*n_runs),
                        speeds.len(),
                        if p == 0 { format!("{} m/s", fmt_num(med)) } else { format!("{:.1}°", med) }
                    ))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
                chart.draw_series(DashedLineSeries::new(vec![(med, 0.0), (med, fmax)], 4, 4, c.stroke_width(1)))?;
            }
            legend(&mut chart, SeriesLabelPosition::UpperRight, 11)?;
        }
        Ok(())
    })?;
    let caption = format!(
        "Every grain seen rising through the plane of the container's rim inside its radius, once per grain, with the velocity of the first series sample above the plane: the distribution of its speed (left, {vbins} bins to the 99th percentile of all crossings, {} m/s) and of its angle above the horizontal (right, 5° bins); the crossings of runs of one projectile, bed, parameter set and engine pooled, each bin as a fraction of the group's crossings. Dashed vertical lines: the group's medians.",
        fmt_num(vmax)
    );
    Ok(Figure { stem: stem.into(), title: title.into(), caption, size, has_data })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::{Case, Engine, WallMesh};
    use crate::engine::{SlipRule, SpringFrame};

    fn ci_cone() -> Case {
        Case::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/ci/cone90-ps2.toml")).unwrap()
    }

    /// The ejected-mass figure gives native runs in another code's conventions their own series,
    /// named by those conventions, so that the CI suite's three cone cases do not share one bar.
    #[test]
    fn native_runs_in_another_codes_conventions_are_their_own_series() {
        let paper = ci_cone();
        assert_eq!(mass_series(&paper, "native"), "PS2 [native]");
        let mut lig = paper.clone();
        lig.options.slip_rule = SlipRule::Truncate;
        lig.spring_frame = SpringFrame::Project;
        lig.options.clip_tensile = true;
        lig.wall_mesh = WallMesh::Facets;
        assert_eq!(Engine::Native.conventions(&lig), Engine::Liggghts.conventions(&lig));
        assert_eq!(mass_series(&lig, "native"), "PS2 [native, LIGGGHTS' conventions]");
        assert_eq!(mass_series(&lig, "liggghts"), "PS2 [liggghts]", "an external engine runs its own");
        let mut custom = paper.clone();
        custom.options.clip_tensile = true;
        assert_eq!(mass_series(&custom, "native"), "PS2 [native, custom conventions]");
    }
}
