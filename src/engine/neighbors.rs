//! Neighbour search: a sorted cell grid with a Verlet skin, a half pair list in CSR form with the
//! contact history stored alongside each pair, and the particle–wall candidate list.
//!
//! * Cells have edge 2 s_max + skin; particles are keyed by cell and (optionally) re-ordered into
//!   cell order at every full rebuild, which keeps neighbours close in memory.
//! * The list is rebuilt only when some grain moved more than half the skin since the last build,
//!   or a grain and a wall together moved more than the skin (`docs/model.md` §6).
//! * A rebuild after which at most [`PARTIAL_SHARE`] of the grains moved (with sleeping, most do
//!   not) is partial: only the moved grains are searched, in the grid kept from the last rebuild,
//!   and the order is kept. It gives exactly the list of a full rebuild without re-ordering.
//! * Each pair (i, j > i) appears once. Rows are sorted by j, so the contact history of the old list
//!   is carried to the new one by a binary search.
//! * Work items are fixed chunks of [`CHUNK`] particles. A pair whose partner lies in the same work
//!   item adds its partner side directly; a pair whose partner lies in a later one (a cross pair)
//!   writes it to a slot of a buffer, and a transposed index of the cross pairs (slots by their
//!   second particle, in pair order) gathers them per particle in a fixed order: the result is
//!   bit-identical for any number of threads.

use super::contact::History;
use super::particles::Particles;
use super::walls::Shape;
use glam::DVec3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Chunk size of every parallel loop over particles. Fixed, so results never depend on threads.
/// It also sets the load balance of the step's loops: 128 instead of 512 made two threads 2.8×
/// slower on a settled 5,233-grain bed (docs/performance.md).
pub const CHUNK: usize = 512;

/// Cell rows in y per slab of the cell order (see [`NeighborList::rebuild`]).
const SLAB: i64 = 4;

/// The pair list, the wall-candidate list and their histories.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct NeighborList {
    /// Verlet skin added to the contact distance (m).
    pub skin: f64,
    /// Re-order particles into cell order at each rebuild.
    pub sort_particles: bool,
    /// Row offsets: pairs of particle i are `row_start[i]..row_start[i + 1]`.
    pub row_start: Vec<u32>,
    /// Second particle of each pair (always > the row's particle).
    pub partner: Vec<u32>,
    /// Contact history of each pair.
    pub history: Vec<History>,
    /// Cross-pair slots of each work item: the cross pairs of chunk c (in pair order) have slots
    /// `cross_start[c]..cross_start[c + 1]`.
    pub cross_start: Vec<u32>,
    /// Transposed offsets: cross-pair slots whose partner is j are
    /// `col_slot[col_start[j]..col_start[j + 1]]`.
    pub col_start: Vec<u32>,
    /// Cross-pair slots grouped by partner, ascending within each group.
    pub col_slot: Vec<u32>,
    /// Later work items that hold a partner of a cross pair of work item c, ascending:
    /// `item_reach[item_reach_start[c]..item_reach_start[c + 1]]`. Derived from the rows when
    /// sleeping asks for it ([`NeighborList::ensure_sleep_index`]); not stored in checkpoints.
    #[serde(skip)]
    pub item_reach_start: Vec<u32>,
    /// See `item_reach_start`.
    #[serde(skip)]
    pub item_reach: Vec<u32>,
    /// Transposed pair index, for sleeping: the rows in which grain j is the partner are
    /// `col_row[col_row_start[j]..col_row_start[j + 1]]`. Derived with `item_reach`.
    #[serde(skip)]
    pub col_row_start: Vec<u32>,
    /// See `col_row_start`.
    #[serde(skip)]
    pub col_row: Vec<u32>,
    /// For sleeping: the first cross-pair slot of each row, counted from its work item's first.
    /// Derived with `item_reach`.
    #[serde(skip)]
    pub row_slot: Vec<u32>,
    /// Particle of each wall candidate (sorted by particle, then by wall).
    pub wall_particle: Vec<u32>,
    /// Global wall index of each wall candidate.
    pub wall_index: Vec<u32>,
    /// Contact history of each wall candidate.
    pub wall_history: Vec<History>,
    /// Particle positions at the last rebuild (m).
    pub ref_pos: Vec<DVec3>,
    /// Number of rebuilds so far.
    pub rebuilds: u64,
    /// Of those, rebuilds that redid only the rows touching grains that moved (see
    /// [`NeighborList::rebuild`]). Not stored in checkpoints.
    #[serde(skip)]
    pub partial_rebuilds: u64,
    /// Largest share of the grains (dimensionless, 0–1) that may have moved since the last
    /// rebuild for the next one to be partial; 0 makes every rebuild full. Not stored in
    /// checkpoints.
    #[serde(skip, default = "default_partial_share")]
    pub partial_share: f64,
    /// The cell grid of the last rebuild, kept for a partial one. Not stored in checkpoints (a
    /// loaded list's first rebuild is full).
    #[serde(skip)]
    grid: Option<Grid>,
}

/// The default of [`NeighborList::partial_share`]: a rebuild is partial while at most half of
/// the grains moved since the last one (docs/performance.md, sleeping).
pub const PARTIAL_SHARE: f64 = 0.5;

fn default_partial_share() -> f64 {
    PARTIAL_SHARE
}

/// Most cells along one axis of a [`Grid`]: with at most this many along each, a cell key fits
/// in 32 bits (grains beyond are clamped into the outer cells, which stays exact).
const MAX_CELLS: i64 = 1600;

/// A cell grid: cells of edge `cell` from the corner `lo`, `dims` cells along each axis, with
/// every grain's cell key at its position at the last rebuild, sorted.
#[derive(Clone, Debug, Default)]
struct Grid {
    lo: DVec3,
    cell: f64,
    dims: [i64; 3],
    skin: f64,
    r_max: f64,
    /// Cell key << 32 | grain, ascending.
    keyed: Vec<u64>,
}

impl Grid {
    /// The grid that covers `pos` with cells of edge 2 `r_max` + `skin`, its keys sorted.
    fn new(pos: &[DVec3], r_max: f64, skin: f64) -> Grid {
        let cell = (2.0 * r_max + skin).max(1e-12);
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for x in pos {
            lo = lo.min(*x);
            hi = hi.max(*x);
        }
        let n = pos.len();
        let dims = if n > 0 { ((hi - lo) / cell).floor() + DVec3::splat(3.0) } else { DVec3::splat(3.0) };
        let dims = dims.min(DVec3::splat(MAX_CELLS as f64));
        let mut grid = Grid {
            lo: if n > 0 { lo } else { DVec3::ZERO },
            cell,
            dims: [dims.x as i64, dims.y as i64, dims.z as i64],
            skin,
            r_max,
            keyed: Vec::new(),
        };
        let mut keyed: Vec<u64> = pos.par_iter().enumerate().map(|(i, x)| grid.entry(*x, i)).collect();
        keyed.par_sort_unstable();
        grid.keyed = keyed;
        grid
    }

    /// Cell coordinates of `x`, clamped to the grid's inner cells so that the ±1 neighbourhood
    /// of every cell is inside the grid. Clamping is monotone and never widens a gap, so two
    /// grains closer than a cell edge stay in neighbouring cells even outside the bounds the
    /// grid was made for (a grain that flew off since).
    #[inline]
    fn coord(&self, x: DVec3) -> (i64, i64, i64) {
        let c = ((x - self.lo) / self.cell).floor();
        let clamp = |v: f64, d: i64| (v.clamp(0.0, (d - 3) as f64) as i64) + 1;
        (clamp(c.x, self.dims[0]), clamp(c.y, self.dims[1]), clamp(c.z, self.dims[2]))
    }

    /// Cell order: slabs of SLAB cell rows in y, each slab layer by layer in z, rows in y, cells
    /// in x. Consecutive x cells stay consecutive (the searches scan x ranges), and a work item
    /// of CHUNK grains spans several layers of a narrow slab, so most of its pairs stay inside
    /// it (docs/performance.md, memory per grain).
    #[inline]
    fn key(&self, (cx, cy, cz): (i64, i64, i64)) -> u64 {
        let [nx, _, nz] = self.dims;
        (((cy / SLAB * nz + cz) * SLAB + cy % SLAB) * nx + cx) as u64
    }

    /// The entry of `keyed` for grain `i` at `x`.
    #[inline]
    fn entry(&self, x: DVec3, i: usize) -> u64 {
        self.key(self.coord(x)) << 32 | i as u64
    }

    /// Calls `f(b)` for every grain `b` of the 27 cells around grain position `x` (in `keyed`).
    #[inline]
    fn around(&self, x: DVec3, mut f: impl FnMut(usize)) {
        let (cx, cy, cz) = self.coord(x);
        for dz in -1..=1 {
            for dy in -1..=1 {
                let k0 = self.key((cx - 1, cy + dy, cz + dz));
                let k1 = self.key((cx + 1, cy + dy, cz + dz));
                let start = self.keyed.partition_point(|&e| e < k0 << 32);
                for &e in &self.keyed[start..] {
                    if e >> 32 > k1 {
                        break;
                    }
                    f((e & u64::from(u32::MAX)) as usize);
                }
            }
        }
    }
}

/// Splits `0..n` into fixed chunks, runs `f` on each in parallel, and concatenates the per-chunk
/// vectors in chunk order.
pub fn chunked_collect<T: Send>(n: usize, f: impl Fn(std::ops::Range<usize>, &mut Vec<T>) + Sync) -> Vec<T> {
    let parts: Vec<Vec<T>> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut out = Vec::new();
            f(c * CHUNK..((c + 1) * CHUNK).min(n), &mut out);
            out
        })
        .collect();
    let total = parts.iter().map(Vec::len).sum();
    let mut all = Vec::with_capacity(total);
    for p in parts {
        all.extend(p);
    }
    all
}

impl NeighborList {
    /// An empty list with the given skin (m).
    pub fn new(skin: f64, sort_particles: bool) -> Self {
        Self { skin, sort_particles, partial_share: PARTIAL_SHARE, ..Default::default() }
    }

    /// Number of candidate pairs.
    pub fn n_pairs(&self) -> usize {
        self.partner.len()
    }

    /// Pair index range of particle `i`'s row.
    #[inline]
    pub fn row(&self, i: usize) -> std::ops::Range<usize> {
        self.row_start[i] as usize..self.row_start[i + 1] as usize
    }

    /// Number of cross pairs (pairs whose partner lies in a later work item).
    pub fn n_cross(&self) -> usize {
        self.col_slot.len()
    }

    /// Fills the indices that sleeping uses (`item_reach`, `col_row`, `row_slot`) for the current
    /// rows if they are not (after a rebuild or a checkpoint).
    pub fn ensure_sleep_index(&mut self) {
        let n = self.row_start.len().saturating_sub(1);
        let chunks = n.div_ceil(CHUNK);
        if self.item_reach_start.len() == chunks + 1 {
            return;
        }
        // The transpose by counting sort, rows ascending within each column.
        self.col_row_start.clear();
        self.col_row_start.resize(n + 1, 0);
        for &b in &self.partner {
            self.col_row_start[b as usize + 1] += 1;
        }
        for j in 0..n {
            self.col_row_start[j + 1] += self.col_row_start[j];
        }
        let mut fill = self.col_row_start.clone();
        self.col_row.clear();
        self.col_row.resize(self.partner.len(), 0);
        self.row_slot.clear();
        self.row_slot.resize(n, 0);
        for c in 0..chunks {
            let end = ((c + 1) * CHUNK).min(n);
            let mut slot = 0u32;
            for i in c * CHUNK..end {
                self.row_slot[i] = slot;
                for &b in &self.partner[self.row_start[i] as usize..self.row_start[i + 1] as usize] {
                    self.col_row[fill[b as usize] as usize] = i as u32;
                    fill[b as usize] += 1;
                    slot += u32::from(b as usize >= end);
                }
            }
        }
        self.item_reach_start.clear();
        self.item_reach.clear();
        self.item_reach_start.push(0);
        for c in 0..chunks {
            let end = ((c + 1) * CHUNK).min(n);
            let from = self.item_reach.len();
            let rows = self.row_start[c * CHUNK] as usize..self.row_start[end] as usize;
            for &b in &self.partner[rows] {
                if b as usize >= end {
                    self.item_reach.push(b / CHUNK as u32);
                }
            }
            self.item_reach[from..].sort_unstable();
            let mut k = from;
            for i in from..self.item_reach.len() {
                if k == from || self.item_reach[i] != self.item_reach[k - 1] {
                    self.item_reach[k] = self.item_reach[i];
                    k += 1;
                }
            }
            self.item_reach.truncate(k);
            self.item_reach_start.push(k as u32);
        }
        self.item_reach.shrink_to_fit();
    }

    /// The later work items holding a partner of a cross pair of work item `c` (after
    /// [`NeighborList::ensure_sleep_index`]).
    #[inline]
    pub fn item_reach(&self, c: usize) -> &[u32] {
        &self.item_reach[self.item_reach_start[c] as usize..self.item_reach_start[c + 1] as usize]
    }

    /// Largest displacement of any particle since the last rebuild (m).
    pub fn max_displacement(&self, p: &Particles) -> f64 {
        if self.ref_pos.len() != p.len() {
            return f64::INFINITY;
        }
        p.pos
            .par_chunks(CHUNK)
            .zip(self.ref_pos.par_chunks(CHUNK))
            .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.distance_squared(*y)).fold(0.0, f64::max))
            .reduce(|| 0.0, f64::max)
            .sqrt()
    }

    /// Rebuilds both lists from the current positions and the walls in their current placement
    /// (`walls`, world frame). Histories of surviving pairs and wall contacts are carried over.
    ///
    /// A full rebuild sorts the grains into cells, re-orders `p` into cell order if enabled, and
    /// returns the permutation applied (new index → old index), so the caller can re-order its
    /// own per-particle data. When at most [`NeighborList::partial_share`] of the grains moved
    /// since the last rebuild (sleeping grains do not move), the rebuild is partial: the order is
    /// kept (`None` is returned), only the moved grains are searched, and every pair of two grains
    /// that did not move keeps its row entry. The list is then exactly the one a full rebuild
    /// without re-ordering would give.
    pub fn rebuild(&mut self, p: &mut Particles, walls: &[Shape]) -> Option<Vec<u32>> {
        let perm = if self.rebuild_partial(p) {
            self.partial_rebuilds += 1;
            None
        } else {
            Some(self.rebuild_full(p))
        };
        self.finish(p, walls, perm.as_deref());
        perm
    }

    /// The grains whose position differs from the last rebuild's, if the rows can be rebuilt
    /// from them: a grid of the same skin and largest radius exists, and they are at most
    /// `partial_share` of the grains.
    fn moved_grains(&self, p: &Particles) -> Option<Vec<u32>> {
        let n = p.len();
        let grid = self.grid.as_ref()?;
        if self.ref_pos.len() != n || self.row_start.len() != n + 1 || grid.keyed.len() != n || grid.skin != self.skin {
            return None;
        }
        if self.partial_share <= 0.0 || grid.r_max != p.max_radius() {
            return None;
        }
        let moved: Vec<u32> = chunked_collect(n, |range, out| {
            out.extend(range.filter(|&i| p.pos[i] != self.ref_pos[i]).map(|i| i as u32));
        });
        (moved.len() as f64 <= self.partial_share * n as f64).then_some(moved)
    }

    /// The partial rebuild (see [`NeighborList::rebuild`]); false, with nothing changed, if the
    /// rebuild must be full.
    fn rebuild_partial(&mut self, p: &Particles) -> bool {
        let n = p.len();
        if self.grid.is_none() && self.ref_pos.len() == n && self.row_start.len() == n + 1 {
            // A loaded list has no grid: the grid is a cache of the positions at the last rebuild,
            // so that a checkpoint changes neither the choice of a partial rebuild nor the order.
            self.grid = Some(Grid::new(&self.ref_pos, p.max_radius(), self.skin));
        }
        let Some(moved) = self.moved_grains(p) else {
            return false;
        };
        let mut grid = self.grid.take().expect("moved_grains checked the grid");
        let mut is_moved = vec![false; n];
        for &m in &moved {
            is_moved[m as usize] = true;
        }
        // The grid at the current positions: the unmoved grains' entries as they were, merged
        // with the moved grains' new ones.
        let mut fresh: Vec<u64> = moved.iter().map(|&m| grid.entry(p.pos[m as usize], m as usize)).collect();
        fresh.sort_unstable();
        let mut keyed = Vec::with_capacity(n);
        {
            let mut old = grid.keyed.iter().filter(|&&e| !is_moved[(e & u64::from(u32::MAX)) as usize]).peekable();
            let mut new = fresh.into_iter().peekable();
            loop {
                let take_old = match (old.peek(), new.peek()) {
                    (Some(o), Some(m)) => **o < *m,
                    (Some(_), None) => true,
                    (None, Some(_)) => false,
                    (None, None) => break,
                };
                if take_old {
                    keyed.push(*old.next().expect("peeked"));
                } else {
                    keyed.push(new.next().expect("peeked"));
                }
            }
        }
        grid.keyed = keyed;
        // Every pair with a moved grain, as (row, partner), row < partner: a moved grain's whole
        // row, and its entries in the rows of unmoved grains before it.
        let (pos, rad, skin) = (&p.pos, &p.radius, self.skin);
        let mut pairs: Vec<(u32, u32)> = moved
            .par_chunks(CHUNK)
            .flat_map_iter(|ms| {
                let mut out = Vec::new();
                for &m in ms {
                    let a = m as usize;
                    grid.around(pos[a], |b| {
                        if b == a || (b < a && is_moved[b]) {
                            return;
                        }
                        let cut = rad[a] + rad[b] + skin;
                        if pos[a].distance_squared(pos[b]) < cut * cut {
                            out.push(if b > a { (m, b as u32) } else { (b as u32, m) });
                        }
                    });
                }
                out
            })
            .collect();
        pairs.par_sort_unstable();
        // The new rows, in the same order: unmoved partners of unmoved grains as they were
        // (history in place), merged with the pairs above (history looked up in the old row).
        let (old_rows, old_partner, old_hist) = (&self.row_start, &self.partner, &self.history);
        let lookup = |a: usize, b: u32| -> History {
            let r = old_rows[a] as usize..old_rows[a + 1] as usize;
            old_partner[r.clone()].binary_search(&b).map_or(History::default(), |k| old_hist[r.start + k])
        };
        let parts: Vec<(Vec<u32>, Vec<u32>, Vec<History>)> = (0..n.div_ceil(CHUNK))
            .into_par_iter()
            .map(|c| {
                let range = c * CHUNK..((c + 1) * CHUNK).min(n);
                let (mut counts, mut partner, mut hist) = (Vec::with_capacity(range.len()), Vec::new(), Vec::new());
                let mut k = pairs.partition_point(|e| (e.0 as usize) < range.start);
                for a in range {
                    let before = partner.len();
                    let k0 = k;
                    while k < pairs.len() && pairs[k].0 as usize == a {
                        k += 1;
                    }
                    let mut new = pairs[k0..k].iter().map(|e| e.1).peekable();
                    if !is_moved[a] {
                        for q in old_rows[a] as usize..old_rows[a + 1] as usize {
                            let b = old_partner[q];
                            if is_moved[b as usize] {
                                continue;
                            }
                            while let Some(m) = new.next_if(|&m| m < b) {
                                partner.push(m);
                                hist.push(lookup(a, m));
                            }
                            partner.push(b);
                            hist.push(old_hist[q]);
                        }
                    }
                    for m in new {
                        partner.push(m);
                        hist.push(lookup(a, m));
                    }
                    counts.push((partner.len() - before) as u32);
                }
                (counts, partner, hist)
            })
            .collect();
        let mut row_start = Vec::with_capacity(n + 1);
        row_start.push(0u32);
        let total = parts.iter().map(|x| x.1.len()).sum();
        let (mut partner, mut history) = (Vec::with_capacity(total), Vec::with_capacity(total));
        for (counts, pp, hh) in parts {
            for c in counts {
                row_start.push(row_start.last().expect("starts at 0") + c);
            }
            partner.extend(pp);
            history.extend(hh);
        }
        self.row_start = row_start;
        self.partner = partner;
        self.history = history;
        self.grid = Some(grid);
        true
    }

    /// Sorts the grains into cells (re-ordering `p` if enabled; returns the permutation, new
    /// index → old index) and finds every pair from scratch, carrying the histories over.
    fn rebuild_full(&mut self, p: &mut Particles) -> Vec<u32> {
        let n = p.len();
        let mut grid = Grid::new(&p.pos, p.max_radius(), self.skin);
        let mut keyed = std::mem::take(&mut grid.keyed);
        let perm: Vec<u32> = if self.sort_particles {
            keyed.iter().map(|&e| (e & u64::from(u32::MAX)) as u32).collect()
        } else {
            (0..n as u32).collect()
        };
        if self.sort_particles {
            p.permute(&perm);
            for (k, e) in keyed.iter_mut().enumerate() {
                *e = (*e >> 32) << 32 | k as u64;
            }
        }
        grid.keyed = keyed;
        // New pair rows: for each particle, partners b > a within s_a + s_b + skin.
        let skin = self.skin;
        let pos = &p.pos;
        let rad = &p.radius;
        let rows: Vec<(u32, u32)> = chunked_collect(n, |range, out| {
            let mut cand: Vec<u32> = Vec::with_capacity(64);
            for a in range {
                cand.clear();
                grid.around(pos[a], |b| {
                    if b > a {
                        let cut = rad[a] + rad[b] + skin;
                        if pos[a].distance_squared(pos[b]) < cut * cut {
                            cand.push(b as u32);
                        }
                    }
                });
                cand.sort_unstable();
                out.push((a as u32, cand.len() as u32));
                out.extend(cand.iter().map(|&b| (u32::MAX, b)));
            }
        });
        let mut row_start = Vec::with_capacity(n + 1);
        let mut partner = Vec::with_capacity(rows.len().saturating_sub(n));
        let mut it = rows.into_iter();
        row_start.push(0u32);
        while let Some((_, cnt)) = it.next() {
            for _ in 0..cnt {
                partner.push(it.next().expect("row entries").1);
            }
            row_start.push(partner.len() as u32);
        }

        // Carry the pair histories over (old indices through the permutation).
        let old_rows = std::mem::take(&mut self.row_start);
        let old_partner = std::mem::take(&mut self.partner);
        let old_hist = std::mem::take(&mut self.history);
        let history: Vec<History> = chunked_collect(n, |range, out| {
            for a in range {
                for &b in &partner[row_start[a] as usize..row_start[a + 1] as usize] {
                    let (oa, ob) = (perm[a], perm[b as usize]);
                    let (i, j) = if oa < ob { (oa, ob) } else { (ob, oa) };
                    let mut h = History::default();
                    if (i as usize) + 1 < old_rows.len() {
                        let r = old_rows[i as usize] as usize..old_rows[i as usize + 1] as usize;
                        if let Ok(pos) = old_partner[r.clone()].binary_search(&j) {
                            h = old_hist[r.start + pos];
                        }
                    }
                    out.push(h);
                }
            }
        });
        self.row_start = row_start;
        self.partner = partner;
        self.history = history;
        self.grid = Some(grid);
        perm
    }

    /// After the rows: the cross-pair index, the wall candidates (histories carried through
    /// `perm`, new index → old index, or in place), and the reference positions.
    fn finish(&mut self, p: &Particles, walls: &[Shape], perm: Option<&[u32]>) {
        let n = p.len();
        let (row_start, partner) = (&self.row_start, &self.partner);
        let (pos, rad, skin) = (&p.pos, &p.radius, self.skin);
        // Cross pairs: slots in pair order, and their transposed index by counting sort (slot
        // order preserved within each column).
        let chunks = n.div_ceil(CHUNK);
        let mut cross_start = Vec::with_capacity(chunks + 1);
        let mut col_start = vec![0u32; n + 1];
        cross_start.push(0u32);
        for c in 0..chunks {
            let end = ((c + 1) * CHUNK).min(n);
            let rows = row_start[c * CHUNK] as usize..row_start[end] as usize;
            let mut cross = 0;
            for &b in partner[rows].iter().filter(|&&b| b as usize >= end) {
                col_start[b as usize + 1] += 1;
                cross += 1;
            }
            cross_start.push(cross_start[c] + cross);
        }
        for j in 0..n {
            col_start[j + 1] += col_start[j];
        }
        let mut fill = col_start.clone();
        let mut col_slot = vec![0u32; col_start[n] as usize];
        let mut slot = 0u32;
        for c in 0..chunks {
            let end = ((c + 1) * CHUNK).min(n);
            for &b in partner[row_start[c * CHUNK] as usize..row_start[end] as usize].iter() {
                if b as usize >= end {
                    col_slot[fill[b as usize] as usize] = slot;
                    fill[b as usize] += 1;
                    slot += 1;
                }
            }
        }

        // Wall candidates, sorted by particle then wall; history by binary search.
        let old_wp = std::mem::take(&mut self.wall_particle);
        let old_wi = std::mem::take(&mut self.wall_index);
        let old_wh = std::mem::take(&mut self.wall_history);
        // Axis-aligned bounds of each wall (from its support function): a grain farther than its
        // reach from a wall's box along any axis cannot touch it. An exact filter (the candidate
        // list is unchanged) that matters for meshes of many small facets.
        let boxes: Vec<(DVec3, DVec3)> = walls
            .iter()
            .map(|s| {
                let hi = DVec3::new(s.support(DVec3::X), s.support(DVec3::Y), s.support(DVec3::Z));
                let lo = -DVec3::new(s.support(DVec3::NEG_X), s.support(DVec3::NEG_Y), s.support(DVec3::NEG_Z));
                (lo, hi)
            })
            .collect();
        let wall_entries: Vec<(u32, u32, History)> = chunked_collect(n, |range, out| {
            for a in range {
                let reach = rad[a] + skin;
                let pad = reach * (1.0 + 1e-6); // well above the supports' rounding
                // The corners of the grain's reach box.
                let (upper, lower) = (pos[a] + pad, pos[a] - pad);
                for (w, shape) in walls.iter().enumerate() {
                    let (blo, bhi) = boxes[w];
                    if upper.cmplt(blo).any() || lower.cmpgt(bhi).any() {
                        continue;
                    }
                    if shape.closest_point(pos[a], reach).is_some() {
                        let oa = perm.map_or(a as u32, |perm| perm[a]);
                        let start = old_wp.partition_point(|&q| q < oa);
                        let mut h = History::default();
                        for k in start..old_wp.len() {
                            if old_wp[k] != oa {
                                break;
                            }
                            if old_wi[k] == w as u32 {
                                h = old_wh[k];
                                break;
                            }
                        }
                        out.push((a as u32, w as u32, h));
                    }
                }
            }
        });
        self.wall_particle = wall_entries.iter().map(|e| e.0).collect();
        self.wall_index = wall_entries.iter().map(|e| e.1).collect();
        self.wall_history = wall_entries.into_iter().map(|e| e.2).collect();

        self.cross_start = cross_start;
        self.col_start = col_start;
        self.col_slot = col_slot;
        self.item_reach_start.clear();
        self.ref_pos.clone_from(&p.pos);
        self.rebuilds += 1;
    }

    /// Heap memory of the pair list's index arrays: row offsets, partners, the cross-pair slots,
    /// their transposed index, and with sleeping the work items' reach, the pairs' transpose and
    /// the rows' first slots (bytes).
    pub fn pair_index_bytes(&self) -> usize {
        (self.row_start.capacity()
            + self.partner.capacity()
            + self.cross_start.capacity()
            + self.col_start.capacity()
            + self.col_slot.capacity()
            + self.item_reach_start.capacity()
            + self.item_reach.capacity()
            + self.col_row_start.capacity()
            + self.col_row.capacity()
            + self.row_slot.capacity())
            * 4
    }

    /// Heap memory of the pairs' contact history (bytes).
    pub fn pair_history_bytes(&self) -> usize {
        self.history.capacity() * std::mem::size_of::<History>()
    }

    /// Heap memory of the wall-candidate list with its contact history (bytes).
    pub fn wall_bytes(&self) -> usize {
        (self.wall_particle.capacity() + self.wall_index.capacity()) * 4
            + self.wall_history.capacity() * std::mem::size_of::<History>()
    }

    /// Releases the spare capacity of the lists (a list decoded from a checkpoint is allocated by
    /// doubling and holds up to twice its length); the lists' contents are unchanged.
    pub fn shrink_to_fit(&mut self) {
        for v in [
            &mut self.row_start,
            &mut self.partner,
            &mut self.cross_start,
            &mut self.col_start,
            &mut self.col_slot,
            &mut self.item_reach_start,
            &mut self.item_reach,
            &mut self.col_row_start,
            &mut self.col_row,
            &mut self.row_slot,
            &mut self.wall_particle,
            &mut self.wall_index,
        ] {
            v.shrink_to_fit();
        }
        self.history.shrink_to_fit();
        self.wall_history.shrink_to_fit();
        self.ref_pos.shrink_to_fit();
        if let Some(g) = self.grid.as_mut() {
            g.keyed.shrink_to_fit();
        }
    }

    /// Heap memory of the positions at the last rebuild and of its cell grid, kept for partial
    /// rebuilds (bytes).
    pub fn ref_pos_bytes(&self) -> usize {
        self.ref_pos.capacity() * std::mem::size_of::<DVec3>()
            + self.grid.as_ref().map_or(0, |g| g.keyed.capacity() * std::mem::size_of::<u64>())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::walls::Plane;

    /// A jittered lattice of 1,680 grains of slightly different radii on a floor (four work
    /// items), with numbered histories.
    fn lattice(rnd: &mut impl FnMut() -> f64) -> (Particles, NeighborList, [Shape; 1]) {
        let r = 1e-3;
        let mut p = Particles::default();
        for ix in 0..14 {
            for iy in 0..12 {
                for iz in 0..10 {
                    let jitter = DVec3::new(rnd(), rnd(), rnd()) * 0.02 * r;
                    let x = DVec3::new(ix as f64, iy as f64, iz as f64) * 2.02 * r + jitter + DVec3::Z * r;
                    p.push(x, DVec3::ZERO, r * (0.95 + 0.05 * rnd()), 1e-5, 0);
                }
            }
        }
        let walls = [Shape::Plane(Plane { origin: DVec3::ZERO, normal: DVec3::Z })];
        let mut nl = NeighborList::new(0.1 * r, true);
        assert!(nl.rebuild(&mut p, &walls).is_some(), "the first rebuild is full");
        for (k, h) in nl.history.iter_mut().enumerate() {
            h.age = k as u32 + 1;
            h.s = DVec3::splat(k as f64);
        }
        for (k, h) in nl.wall_history.iter_mut().enumerate() {
            h.age = k as u32 + 1;
        }
        (p, nl, walls)
    }

    fn xorshift(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Every index and history of the two lists, and the pairs against a brute-force search.
    fn assert_same_lists(a: &NeighborList, b: &NeighborList, p: &Particles) {
        assert_eq!(a.row_start, b.row_start, "row offsets");
        assert_eq!(a.partner, b.partner, "partners");
        assert_eq!(a.history, b.history, "pair histories");
        assert_eq!((&a.cross_start, &a.col_start, &a.col_slot), (&b.cross_start, &b.col_start, &b.col_slot));
        assert_eq!((&a.wall_particle, &a.wall_index), (&b.wall_particle, &b.wall_index), "wall candidates");
        assert_eq!(a.wall_history, b.wall_history, "wall histories");
        assert_eq!(a.ref_pos, p.pos);
        for i in 0..p.len() {
            let expect: Vec<u32> = (i + 1..p.len())
                .filter(|&j| {
                    let cut = p.radius[i] + p.radius[j] + a.skin;
                    p.pos[i].distance_squared(p.pos[j]) < cut * cut
                })
                .map(|j| j as u32)
                .collect();
            assert_eq!(&a.partner[a.row(i)], &expect[..], "row {i} against a brute-force search");
        }
    }

    /// Grains far outside the bed (20 m away: ten thousand cells along an axis) make the grid
    /// clamp them into its outer cells, and every pair is still found.
    #[test]
    fn grains_far_away_are_clamped_into_the_outer_cells() {
        let mut rnd = xorshift(7);
        let (mut p, mut nl, walls) = lattice(&mut rnd);
        let (r5, r6) = (p.radius[5], p.radius[6]);
        p.pos[5] = DVec3::new(20.0, 0.0, 0.0);
        p.pos[6] = DVec3::new(20.0, 0.0, 0.99 * (r5 + r6));
        p.pos[7] = DVec3::new(-5.0, -20.0, 3.0);
        nl.partial_share = 0.0;
        assert!(nl.rebuild(&mut p, &walls).is_some());
        let grid = nl.grid.as_ref().expect("a full rebuild keeps its grid");
        assert_eq!(grid.dims[0], MAX_CELLS, "{:?}", grid.dims);
        assert_same_lists(&nl, &nl, &p);
        let far = p.pos.iter().filter(|x| x.x > 10.0).count();
        assert_eq!(far, 2);
        assert!(nl.n_pairs() > 0 && (0..p.len()).any(|i| p.pos[i].x > 10.0 && !nl.partner[nl.row(i)].is_empty()));
    }

    /// With a tenth of the grains moved (by up to a radius, and a few far outside the cells of
    /// the last rebuild, above and below), a partial rebuild gives exactly the list of a full
    /// rebuild that keeps the order: rows, carried histories, cross pairs and wall candidates;
    /// twice in a row (the second from the grid the first one updated).
    #[test]
    fn a_partial_rebuild_is_the_full_rebuild_in_the_same_order() {
        let mut rnd = xorshift(0x5eed);
        let (mut p, mut nl, walls) = lattice(&mut rnd);
        let n = p.len();
        assert!(n.div_ceil(CHUNK) >= 4);
        for round in 0..2 {
            for k in 0..n / 10 {
                let i = (k * 7919 + round * 31) % n;
                p.pos[i] += match k % 40 {
                    0 => DVec3::new(0.0, 0.0, 0.05),
                    1 => DVec3::new(-0.03, 0.01, -0.02),
                    _ => (DVec3::new(rnd(), rnd(), rnd()) - 0.5) * 2e-3,
                };
            }
            let mut full = nl.clone();
            full.partial_share = 0.0;
            full.sort_particles = false;
            let mut pf = p.clone();
            assert!(full.rebuild(&mut pf, &walls).is_some());
            assert!(nl.rebuild(&mut p, &walls).is_none(), "a tenth moved: the rebuild is partial");
            assert_eq!(nl.partial_rebuilds, round as u64 + 1);
            assert_eq!(pf, p, "a rebuild that keeps the order leaves the grains as they are");
            assert_same_lists(&nl, &full, &p);
            assert!(nl.history.iter().any(|h| h.age != 0) && nl.history.iter().any(|h| h.age == 0));
        }
        // More than the share moved: full, and sorted again.
        for x in p.pos.iter_mut().skip(1).step_by(5) {
            *x += DVec3::new(1e-4, 0.0, 0.0);
        }
        assert!(nl.rebuild(&mut p, &walls).is_none(), "a fifth moved: the rebuild is partial");
        for x in p.pos.iter_mut().step_by(3) {
            *x += DVec3::new(1e-4, 0.0, 0.0);
        }
        for x in p.pos.iter_mut().skip(1).step_by(3) {
            *x += DVec3::new(1e-4, 0.0, 0.0);
        }
        assert!(nl.rebuild(&mut p, &walls).is_some(), "two thirds moved: the rebuild is full");
        assert_eq!(nl.partial_rebuilds, 3);
        // Nothing moved: partial, and nothing changes.
        let before = nl.clone();
        assert!(nl.rebuild(&mut p, &walls).is_none());
        assert_same_lists(&nl, &before, &p);
    }
}
