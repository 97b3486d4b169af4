//! Occupancy grid built from the walls (and static people), inflated by a
//! robot's footprint, and A* over it.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use adaptask_mission::map::Map;

/// Cell size, metres.
pub const RESOLUTION: f64 = 0.1;
/// Extra clearance added to the footprint when inflating obstacles, metres.
pub const CLEARANCE: f64 = 0.12;

/// A disc obstacle (a person).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre x.
    pub x: f64,
    /// Centre y.
    pub y: f64,
    /// Radius.
    pub r: f64,
}

/// An entry of the open set: lowest `f` first, ties by the lower cell index.
#[derive(PartialEq)]
struct Open {
    f: f64,
    cell: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.cell.cmp(&self.cell))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// An occupancy grid for one footprint radius.
#[derive(Debug, Clone)]
pub struct Grid {
    origin: [f64; 2],
    width: usize,
    height: usize,
    blocked: Vec<bool>,
}

/// Distance from `p` to the segment `a`–`b`.
pub(crate) fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (cx, cy) = (a[0] + t * dx, a[1] + t * dy);
    ((p[0] - cx).powi(2) + (p[1] - cy).powi(2)).sqrt()
}

/// The bounding box of walls, rooms and places, with a margin.
pub fn map_bounds(map: &Map) -> ([f64; 2], [f64; 2]) {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    let mut add = |p: [f64; 2]| {
        for i in 0..2 {
            min[i] = min[i].min(p[i]);
            max[i] = max[i].max(p[i]);
        }
    };
    for w in &map.walls {
        add(w.from);
        add(w.to);
    }
    for r in map.rooms.values() {
        add(r.min);
        add(r.max);
    }
    for p in map.places.values() {
        add([p.x, p.y]);
    }
    if !min[0].is_finite() {
        return ([-1.0, -1.0], [1.0, 1.0]);
    }
    ([min[0] - 0.5, min[1] - 0.5], [max[0] + 0.5, max[1] + 0.5])
}

impl Grid {
    /// Builds the grid for a robot of footprint `radius`; `discs` are extra
    /// obstacles. Cells outside every room are blocked when the map has rooms.
    ///
    /// A cell is blocked when its centre lies outside every room, within the
    /// inflation (`radius` + [`CLEARANCE`]) of a wall, or within a disc's
    /// radius plus the inflation. Each wall and disc visits only the cells
    /// near it and the rooms are summed in one pass, so building costs the
    /// grid's size plus what the walls cover, not cells × walls.
    pub fn build(map: &Map, radius: f64, discs: &[Disc]) -> Self {
        let (min, max) = map_bounds(map);
        let width = ((max[0] - min[0]) / RESOLUTION).ceil() as usize + 1;
        let height = ((max[1] - min[1]) / RESOLUTION).ceil() as usize + 1;
        let inflate = radius + CLEARANCE;
        let mut grid = Self {
            origin: min,
            width,
            height,
            blocked: vec![!map.rooms.is_empty(); width * height],
        };
        grid.open_rooms(map);
        for w in &map.walls {
            grid.block_near_segment(w.from, w.to, inflate);
        }
        for d in discs {
            grid.block_near_segment([d.x, d.y], [d.x, d.y], d.r + inflate);
        }
        grid
    }

    /// Unblocks every cell whose centre lies in a room (a room's borders
    /// included), summing the rooms' index rectangles in one pass.
    fn open_rooms(&mut self, map: &Map) {
        if map.rooms.is_empty() {
            return;
        }
        let stride = self.width + 1;
        let mut diff = vec![0i64; stride * (self.height + 1)];
        for room in map.rooms.values() {
            let (Some((x0, x1)), Some((y0, y1))) = (
                self.centres_within(0, room.min[0], room.max[0]),
                self.centres_within(1, room.min[1], room.max[1]),
            ) else {
                continue;
            };
            diff[y0 * stride + x0] += 1;
            diff[y0 * stride + x1 + 1] -= 1;
            diff[(y1 + 1) * stride + x0] -= 1;
            diff[(y1 + 1) * stride + x1 + 1] += 1;
        }
        for cy in 0..=self.height {
            for cx in 0..=self.width {
                let mut v = diff[cy * stride + cx];
                if cx > 0 {
                    v += diff[cy * stride + cx - 1];
                }
                if cy > 0 {
                    v += diff[(cy - 1) * stride + cx];
                }
                if cx > 0 && cy > 0 {
                    v -= diff[(cy - 1) * stride + cx - 1];
                }
                diff[cy * stride + cx] = v;
                if cx < self.width && cy < self.height && v > 0 {
                    self.blocked[cy * self.width + cx] = false;
                }
            }
        }
    }

    /// The first and last index along `axis` (0: x, 1: y) whose cell centre
    /// lies in `[lo, hi]`, computed as [`Grid::center`] computes centres;
    /// `None` when there is none.
    fn centres_within(&self, axis: usize, lo: f64, hi: f64) -> Option<(usize, usize)> {
        let n = if axis == 0 { self.width } else { self.height };
        let c = |i: usize| self.origin[axis] + i as f64 * RESOLUTION;
        // Also `None` for a NaN bound (no order between lo and hi).
        if !matches!(
            lo.partial_cmp(&hi),
            Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
        ) || n == 0
        {
            return None;
        }
        let guess =
            |v: f64| ((v - self.origin[axis]) / RESOLUTION).clamp(0.0, n as f64 - 1.0) as usize;
        let mut a = guess(lo);
        while a > 0 && c(a - 1) >= lo {
            a -= 1;
        }
        while a < n && c(a) < lo {
            a += 1;
        }
        let mut b = guess(hi);
        while b + 1 < n && c(b + 1) <= hi {
            b += 1;
        }
        loop {
            if c(b) <= hi {
                break;
            }
            if b == 0 {
                return None;
            }
            b -= 1;
        }
        (a < n && a <= b).then_some((a, b))
    }

    /// Blocks every cell whose centre lies closer than `reach` to the segment
    /// `a`–`b` (a point when `a` = `b`), visiting row by row only the cells
    /// the segment's `reach` can cover.
    fn block_near_segment(&mut self, a: [f64; 2], b: [f64; 2], reach: f64) {
        let Some((r0, r1)) = self.centres_within(1, a[1].min(b[1]) - reach, a[1].max(b[1]) + reach)
        else {
            return;
        };
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        for cy in r0..=r1 {
            let y = self.origin[1] + cy as f64 * RESOLUTION;
            // The part of the segment within `reach` (and a cell, against
            // rounding) of this row, then the x it spans, widened likewise.
            let band = reach + RESOLUTION;
            let (t0, t1) = if dy == 0.0 {
                (0.0, 1.0)
            } else {
                let (ta, tb) = ((y - band - a[1]) / dy, (y + band - a[1]) / dy);
                (ta.min(tb).max(0.0), ta.max(tb).min(1.0))
            };
            if t0 > t1 {
                continue;
            }
            let (xa, xb) = (a[0] + t0 * dx, a[0] + t1 * dx);
            let Some((c0, c1)) = self.centres_within(0, xa.min(xb) - band, xa.max(xb) + band)
            else {
                continue;
            };
            for cx in c0..=c1 {
                if segment_distance(self.center(cx, cy), a, b) < reach {
                    self.blocked[cy * self.width + cx] = true;
                }
            }
        }
    }

    /// Blocks the cells within `r` + the footprint inflation of a point (a temporary obstacle).
    pub fn block_disc(&mut self, disc: Disc, radius: f64) {
        let reach = disc.r + radius + CLEARANCE;
        let (lo, hi) = (
            self.cell_of(disc.x - reach, disc.y - reach),
            self.cell_of(disc.x + reach, disc.y + reach),
        );
        let (Some(lo), Some(hi)) = (lo, hi) else {
            return;
        };
        for cy in lo.1..=hi.1 {
            for cx in lo.0..=hi.0 {
                let p = self.center(cx, cy);
                if ((p[0] - disc.x).powi(2) + (p[1] - disc.y).powi(2)).sqrt() < reach {
                    self.blocked[cy * self.width + cx] = true;
                }
            }
        }
    }

    fn center(&self, cx: usize, cy: usize) -> [f64; 2] {
        [
            self.origin[0] + cx as f64 * RESOLUTION,
            self.origin[1] + cy as f64 * RESOLUTION,
        ]
    }

    fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let cx = ((x - self.origin[0]) / RESOLUTION).round();
        let cy = ((y - self.origin[1]) / RESOLUTION).round();
        let cx = cx.clamp(0.0, (self.width - 1) as f64) as usize;
        let cy = cy.clamp(0.0, (self.height - 1) as f64) as usize;
        if x.is_finite() && y.is_finite() {
            Some((cx, cy))
        } else {
            None
        }
    }

    /// Whether the point's cell is free (false outside the grid).
    pub fn is_free(&self, x: f64, y: f64) -> bool {
        let cx = ((x - self.origin[0]) / RESOLUTION).round();
        let cy = ((y - self.origin[1]) / RESOLUTION).round();
        if cx < 0.0 || cy < 0.0 || cx >= self.width as f64 || cy >= self.height as f64 {
            return false;
        }
        !self.blocked[cy as usize * self.width + cx as usize]
    }

    /// The free cell nearest to a point within `reach` metres, by breadth-first search.
    fn nearest_free(&self, x: f64, y: f64, reach: f64) -> Option<usize> {
        let (cx, cy) = self.cell_of(x, y)?;
        let start = cy * self.width + cx;
        if !self.blocked[start] {
            return Some(start);
        }
        let cells = (reach / RESOLUTION).ceil() as i64;
        let mut best: Option<(i64, usize)> = None;
        for dy in -cells..=cells {
            for dx in -cells..=cells {
                let (nx, ny) = (cx as i64 + dx, cy as i64 + dy);
                if nx < 0 || ny < 0 || nx >= self.width as i64 || ny >= self.height as i64 {
                    continue;
                }
                let d2 = dx * dx + dy * dy;
                if d2 > cells * cells {
                    continue;
                }
                let index = ny as usize * self.width + nx as usize;
                if !self.blocked[index] && best.is_none_or(|(b, i)| (d2, index) < (b, i)) {
                    best = Some((d2, index));
                }
            }
        }
        best.map(|(_, index)| index)
    }

    /// The centre of the free cell nearest to (x, y) within `reach` metres.
    pub fn nearest_free_point(&self, x: f64, y: f64, reach: f64) -> Option<[f64; 2]> {
        self.nearest_free(x, y, reach)
            .map(|c| self.center(c % self.width, c / self.width))
    }

    /// The nearest free cell, by path length over free cells (8-connected,
    /// no corner cutting, at most `reach` metres of path), whose centre
    /// satisfies `accept`, starting from the free cell nearest to `from`
    /// (within 0.3 m); returns the smoothed path there.
    pub fn escape(
        &self,
        from: [f64; 2],
        reach: f64,
        accept: impl Fn([f64; 2]) -> bool,
    ) -> Option<Vec<[f64; 2]>> {
        let start = self.nearest_free(from[0], from[1], 0.3)?;
        let limit = reach / RESOLUTION;
        let mut cost = vec![f64::INFINITY; self.blocked.len()];
        let mut parent = vec![usize::MAX; self.blocked.len()];
        let mut open = BinaryHeap::new();
        cost[start] = 0.0;
        open.push(Open {
            f: 0.0,
            cell: start,
        });
        while let Some(Open { f, cell }) = open.pop() {
            if f > cost[cell] {
                continue;
            }
            if accept(self.center(cell % self.width, cell / self.width)) {
                return Some(self.smooth(&self.chain(&parent, start, cell)));
            }
            for (next, step) in self.neighbours(cell) {
                let candidate = f + step;
                if candidate <= limit && candidate < cost[next] {
                    cost[next] = candidate;
                    parent[next] = cell;
                    open.push(Open {
                        f: candidate,
                        cell: next,
                    });
                }
            }
        }
        None
    }

    /// This grid with every free cell blocked that cannot be reached from
    /// the free cell nearest to `from` (within 0.3 m); all blocked when
    /// there is none.
    pub fn reachable_from(&self, from: [f64; 2]) -> Grid {
        let mut reached = vec![false; self.blocked.len()];
        if let Some(start) = self.nearest_free(from[0], from[1], 0.3) {
            let mut stack = vec![start];
            reached[start] = true;
            while let Some(cell) = stack.pop() {
                for (next, _) in self.neighbours(cell) {
                    if !reached[next] {
                        reached[next] = true;
                        stack.push(next);
                    }
                }
            }
        }
        Grid {
            blocked: reached.iter().map(|r| !r).collect(),
            ..self.clone()
        }
    }

    /// The cells [`Grid::nearest_free_point`] looks at around each of
    /// `points` within `reach` metres, as a mask over the cells: the goal of
    /// [`Grid::reaches_any`].
    pub fn goal_mask(&self, points: impl IntoIterator<Item = [f64; 2]>, reach: f64) -> Vec<bool> {
        let mut mask = vec![false; self.blocked.len()];
        let cells = (reach / RESOLUTION).ceil() as i64;
        for [x, y] in points {
            let Some((cx, cy)) = self.cell_of(x, y) else {
                continue;
            };
            for dy in -cells..=cells {
                for dx in -cells..=cells {
                    let (nx, ny) = (cx as i64 + dx, cy as i64 + dy);
                    if nx < 0 || ny < 0 || nx >= self.width as i64 || ny >= self.height as i64 {
                        continue;
                    }
                    if dx * dx + dy * dy <= cells * cells {
                        mask[ny as usize * self.width + nx as usize] = true;
                    }
                }
            }
        }
        mask
    }

    /// Whether the free cells reachable from `from` (as
    /// [`Grid::reachable_from`] reaches them) include a cell of `goal` (a
    /// [`Grid::goal_mask`]): the same answer as asking `nearest_free_point`
    /// of each point on the reached grid, but the search stops at the first
    /// goal cell instead of flooding the whole map.
    pub fn reaches_any(&self, from: [f64; 2], goal: &[bool]) -> bool {
        let Some(start) = self.nearest_free(from[0], from[1], 0.3) else {
            return false;
        };
        let mut reached = vec![false; self.blocked.len()];
        let mut stack = vec![start];
        reached[start] = true;
        while let Some(cell) = stack.pop() {
            if goal.get(cell).copied().unwrap_or(false) {
                return true;
            }
            for (next, _) in self.neighbours(cell) {
                if !reached[next] {
                    reached[next] = true;
                    stack.push(next);
                }
            }
        }
        false
    }

    /// The cells from `start` to `end` along `parent` links.
    fn chain(&self, parent: &[usize], start: usize, end: usize) -> Vec<usize> {
        let mut path = vec![end];
        let mut at = end;
        while at != start {
            at = parent[at];
            path.push(at);
        }
        path.reverse();
        path
    }

    /// The free 8-neighbours of a cell with their step costs (no corner
    /// cutting between two blocked orthogonal cells).
    fn neighbours(&self, cell: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let w = self.width as i64;
        let (x, y) = ((cell % self.width) as i64, (cell / self.width) as i64);
        [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ]
        .into_iter()
        .filter_map(move |(dx, dy)| {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= w || ny >= self.height as i64 {
                return None;
            }
            let next = (ny * w + nx) as usize;
            if self.blocked[next] {
                return None;
            }
            if dx != 0 && dy != 0 {
                let a = (y * w + nx) as usize;
                let b = (ny * w + x) as usize;
                if self.blocked[a] || self.blocked[b] {
                    return None;
                }
            }
            let step = if dx != 0 && dy != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            Some((next, step))
        })
    }

    /// A* from `start` to `goal` (points); the start may sit up to 0.3 m
    /// inside an inflated obstacle, the goal up to `goal_tolerance`.
    /// Returns smoothed waypoints ending at the goal cell, or `None` when no path exists.
    pub fn plan(
        &self,
        start: [f64; 2],
        goal: [f64; 2],
        goal_tolerance: f64,
    ) -> Option<Vec<[f64; 2]>> {
        let s = self.nearest_free(start[0], start[1], 0.3)?;
        let g = self.nearest_free(goal[0], goal[1], goal_tolerance)?;
        let cells = self.astar(s, g)?;
        let mut points: Vec<[f64; 2]> = self.smooth(&cells);
        if let Some(last) = points.last_mut() {
            let goal_free = self.is_free(goal[0], goal[1]);
            if goal_free {
                *last = goal;
            }
        }
        Some(points)
    }

    fn astar(&self, start: usize, goal: usize) -> Option<Vec<usize>> {
        let (gx, gy) = ((goal % self.width) as f64, (goal / self.width) as f64);
        let heuristic = |cell: usize| {
            let dx = ((cell % self.width) as f64 - gx).abs();
            let dy = ((cell / self.width) as f64 - gy).abs();
            dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
        };
        let mut cost = vec![f64::INFINITY; self.blocked.len()];
        let mut parent = vec![usize::MAX; self.blocked.len()];
        let mut open = BinaryHeap::new();
        cost[start] = 0.0;
        open.push(Open {
            f: heuristic(start),
            cell: start,
        });
        while let Some(Open { cell, .. }) = open.pop() {
            if cell == goal {
                return Some(self.chain(&parent, start, goal));
            }
            for (next, step) in self.neighbours(cell) {
                let candidate = cost[cell] + step;
                if candidate < cost[next] {
                    cost[next] = candidate;
                    parent[next] = cell;
                    open.push(Open {
                        f: candidate + heuristic(next),
                        cell: next,
                    });
                }
            }
        }
        None
    }

    fn line_free(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        let length = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let samples = (length / (RESOLUTION * 0.5)).ceil().max(1.0) as usize;
        (0..=samples).all(|i| {
            let t = i as f64 / samples as f64;
            self.is_free(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        })
    }

    /// Drops intermediate cells while the straight line stays free.
    fn smooth(&self, cells: &[usize]) -> Vec<[f64; 2]> {
        let points: Vec<[f64; 2]> = cells
            .iter()
            .map(|&c| self.center(c % self.width, c / self.width))
            .collect();
        let mut out = Vec::new();
        let mut anchor = 0;
        while anchor + 1 < points.len() {
            let mut next = anchor + 1;
            while next + 1 < points.len() && self.line_free(points[anchor], points[next + 1]) {
                next += 1;
            }
            out.push(points[next]);
            anchor = next;
        }
        if out.is_empty()
            && let Some(first) = points.first()
        {
            out.push(*first);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_mission::map::Wall;

    fn boxed() -> Map {
        let mut map = Map::default();
        for (from, to) in [
            ([0.0, 0.0], [6.0, 0.0]),
            ([6.0, 0.0], [6.0, 4.0]),
            ([6.0, 4.0], [0.0, 4.0]),
            ([0.0, 4.0], [0.0, 0.0]),
            // a wall across the middle with a gap at the top
            ([3.0, 0.0], [3.0, 3.0]),
        ] {
            map.walls.push(Wall { from, to });
        }
        map
    }

    /// The grid by its definition, cell by cell: outside every room, near a
    /// wall or near a disc.
    fn by_definition(map: &Map, radius: f64, discs: &[Disc]) -> Vec<bool> {
        let grid = Grid::build(map, radius, discs);
        let inflate = radius + CLEARANCE;
        let mut blocked = Vec::new();
        for cy in 0..grid.height {
            for cx in 0..grid.width {
                let p = grid.center(cx, cy);
                let outside =
                    !map.rooms.is_empty() && !map.rooms.values().any(|r| r.contains(p[0], p[1]));
                let near_wall = map
                    .walls
                    .iter()
                    .any(|w| segment_distance(p, w.from, w.to) < inflate);
                let near_disc = discs
                    .iter()
                    .any(|d| ((p[0] - d.x).powi(2) + (p[1] - d.y).powi(2)).sqrt() < d.r + inflate);
                blocked.push(outside || near_wall || near_disc);
            }
        }
        blocked
    }

    #[test]
    fn building_visits_only_what_walls_cover_and_gives_the_definition() {
        use adaptask_mission::map::Room;
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
        for case in 0..40 {
            let mut map = boxed();
            for _ in 0..rng.random_range(0..12) {
                let mut p = || [rng.random_range(-3.0..9.0), rng.random_range(-3.0..7.0)];
                let (from, to) = (p(), if case % 5 == 0 { [0.5, 0.5] } else { p() });
                map.walls.push(Wall { from, to });
            }
            for i in 0..rng.random_range(0..4) {
                let (x, y) = (rng.random_range(-2.0..6.0), rng.random_range(-2.0..4.0));
                let (w, h) = (rng.random_range(0.0..5.0), rng.random_range(0.0..5.0));
                map.rooms.insert(
                    format!("r{i}"),
                    Room {
                        min: [x, y],
                        max: [x + w, y + h],
                    },
                );
            }
            let discs: Vec<Disc> = (0..rng.random_range(0..3))
                .map(|_| Disc {
                    x: rng.random_range(0.0..6.0),
                    y: rng.random_range(0.0..4.0),
                    r: 0.25,
                })
                .collect();
            for radius in [0.105, 0.22, 0.25] {
                let grid = Grid::build(&map, radius, &discs);
                assert_eq!(
                    grid.blocked,
                    by_definition(&map, radius, &discs),
                    "case {case}"
                );
            }
        }
    }

    #[test]
    fn plans_around_a_wall() {
        let grid = Grid::build(&boxed(), 0.1, &[]);
        let path = grid
            .plan([1.0, 1.0], [5.0, 1.0], 0.2)
            .expect("path through the gap");
        assert!(
            path.iter().any(|p| p[1] > 3.0),
            "goes through the gap: {path:?}"
        );
        assert_eq!(path.last().copied(), Some([5.0, 1.0]));
    }

    #[test]
    fn no_path_into_a_closed_box() {
        let mut map = boxed();
        map.walls.push(Wall {
            from: [3.0, 3.0],
            to: [3.0, 4.0],
        });
        let grid = Grid::build(&map, 0.1, &[]);
        assert_eq!(grid.plan([1.0, 1.0], [5.0, 1.0], 0.2), None);
    }
}
