//! Neighbour search: a sorted cell grid with a Verlet skin, a half pair list in CSR form with the
//! contact history stored alongside each pair, and the particle–wall candidate list.
//!
//! * Cells have edge 2 s_max + skin; particles are keyed by cell and (optionally) re-ordered into
//!   cell order at every rebuild, which keeps neighbours close in memory.
//! * The list is rebuilt only when some grain moved more than half the skin since the last build,
//!   or a grain and a wall together moved more than the skin (`docs/model.md` §6).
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
        Self { skin, sort_particles, ..Default::default() }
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
    /// (`walls`, world frame). Re-orders `p` into cell order if enabled and returns the
    /// permutation applied (new index → old index), so the caller can re-order its own per-particle
    /// data. Histories of surviving pairs and wall contacts are carried over.
    pub fn rebuild(&mut self, p: &mut Particles, walls: &[Shape]) -> Vec<u32> {
        let n = p.len();
        let r_max = p.max_radius();
        let cell = (2.0 * r_max + self.skin).max(1e-12);
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for x in &p.pos {
            lo = lo.min(*x);
            hi = hi.max(*x);
        }
        let dims = if n > 0 { ((hi - lo) / cell).floor() + DVec3::splat(3.0) } else { DVec3::ONE };
        let nx = dims.x as i64;
        let coord = |x: DVec3| -> (i64, i64, i64) {
            let c = ((x - lo) / cell).floor();
            (c.x as i64 + 1, c.y as i64 + 1, c.z as i64 + 1)
        };
        // Cell order: slabs of SLAB cell rows in y, each slab layer by layer in z, rows in y, cells
        // in x. Consecutive x cells stay consecutive (the search below scans x ranges), and a work
        // item of CHUNK grains spans several layers of a narrow slab, so most of its pairs stay
        // inside it (docs/performance.md, memory per grain).
        let nz = dims.z as i64;
        let key = |(cx, cy, cz): (i64, i64, i64)| ((cy / SLAB * nz + cz) * SLAB + cy % SLAB) * nx + cx;

        let mut keyed: Vec<(i64, u32)> =
            p.pos.par_iter().enumerate().map(|(i, x)| (key(coord(*x)), i as u32)).collect();
        keyed.par_sort_unstable();

        let perm: Vec<u32> =
            if self.sort_particles { keyed.iter().map(|k| k.1).collect() } else { (0..n as u32).collect() };
        if self.sort_particles {
            p.permute(&perm);
            for (k, e) in keyed.iter_mut().enumerate() {
                e.1 = k as u32;
            }
        }
        let keys: Vec<i64> = keyed.iter().map(|k| k.0).collect();
        // New pair rows: for each particle, partners b > a within s_a + s_b + skin.
        let skin = self.skin;
        let pos = &p.pos;
        let rad = &p.radius;
        let rows: Vec<(u32, u32)> = chunked_collect(n, |range, out| {
            let mut cand: Vec<u32> = Vec::with_capacity(64);
            for a in range {
                cand.clear();
                let (cx, cy, cz) = coord(pos[a]);
                for dz in -1..=1 {
                    for dy in -1..=1 {
                        let k0 = key((cx - 1, cy + dy, cz + dz));
                        let k1 = key((cx + 1, cy + dy, cz + dz));
                        let start = keys.partition_point(|&k| k < k0);
                        for e in &keyed[start..] {
                            if e.0 > k1 {
                                break;
                            }
                            let b = e.1 as usize;
                            if b > a {
                                let cut = rad[a] + rad[b] + skin;
                                if pos[a].distance_squared(pos[b]) < cut * cut {
                                    cand.push(b as u32);
                                }
                            }
                        }
                    }
                }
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
                        let oa = perm[a];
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

        self.row_start = row_start;
        self.partner = partner;
        self.history = history;
        self.cross_start = cross_start;
        self.col_start = col_start;
        self.col_slot = col_slot;
        self.item_reach_start.clear();
        self.ref_pos = p.pos.clone();
        self.rebuilds += 1;
        perm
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

    /// Heap memory of the positions at the last rebuild (bytes).
    pub fn ref_pos_bytes(&self) -> usize {
        self.ref_pos.capacity() * std::mem::size_of::<DVec3>()
    }
}
