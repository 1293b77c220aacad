//! The workspace: a uniform square grid of cells, 4-connected (spec §1.1).
//!
//! Cell `(col, row)` covers `[col·d, (col+1)·d] × [row·d, (row+1)·d]`, row 0 at the bottom
//! (y grows upwards). A cell value 0 is an obstacle; a value > 0 is the cell's speed limit
//! `v_j^max` (particle model) or its workspace cost rate `c_j` (aircraft model). Adjacency means
//! "share an edge segment": diagonal neighbours share only a point and carry no target set.

use crate::error::{check, Error, Result};

/// Largest number of columns or rows.
pub const MAX_SIDE: usize = 256;
/// Largest cell value accepted (speed limit or cost rate).
pub const MAX_VALUE: f64 = 1e6;
/// Largest cell side.
pub const MAX_CELL_SIZE: f64 = 1e6;

/// A cell of the grid by column and row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cell {
    /// Column, 0 at the left.
    pub col: usize,
    /// Row, 0 at the bottom.
    pub row: usize,
}

impl Cell {
    /// The cell at `(col, row)`.
    pub fn new(col: usize, row: usize) -> Self {
        Self { col, row }
    }
}

/// One of the four grid directions, counter-clockwise from east.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dir {
    /// +x.
    East,
    /// +y.
    North,
    /// −x.
    West,
    /// −y.
    South,
}

impl Dir {
    /// All four, counter-clockwise from east.
    pub const ALL: [Dir; 4] = [Dir::East, Dir::North, Dir::West, Dir::South];

    /// The unit vector.
    pub fn unit(self) -> (f64, f64) {
        match self {
            Dir::East => (1.0, 0.0),
            Dir::North => (0.0, 1.0),
            Dir::West => (-1.0, 0.0),
            Dir::South => (0.0, -1.0),
        }
    }

    /// The heading of the unit vector (rad): 0, π/2, π, −π/2.
    pub fn heading(self) -> f64 {
        match self {
            Dir::East => 0.0,
            Dir::North => std::f64::consts::FRAC_PI_2,
            Dir::West => std::f64::consts::PI,
            Dir::South => -std::f64::consts::FRAC_PI_2,
        }
    }

    /// The direction a quarter turn to the left.
    pub fn left(self) -> Dir {
        match self {
            Dir::East => Dir::North,
            Dir::North => Dir::West,
            Dir::West => Dir::South,
            Dir::South => Dir::East,
        }
    }

    /// The direction a quarter turn to the right.
    pub fn right(self) -> Dir {
        self.left().left().left()
    }
}

/// The move from one cell to the next one relative to the previous move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Turn {
    /// Across parallel edges (Type 1 traversal).
    Straight,
    /// Across adjacent edges, turning left (Type 2).
    Left,
    /// Across adjacent edges, turning right (Type 2, mirrored).
    Right,
}

impl Turn {
    /// The turn from travelling along `a` to travelling along `b`; `None` for a U-turn.
    pub fn between(a: Dir, b: Dir) -> Option<Turn> {
        if a == b {
            Some(Turn::Straight)
        } else if a.left() == b {
            Some(Turn::Left)
        } else if a.right() == b {
            Some(Turn::Right)
        } else {
            None
        }
    }
}

/// The grid: size, cell side and one value per cell (row-major, row 0 at the bottom).
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    cols: usize,
    rows: usize,
    cell_size: f64,
    cells: Vec<f64>,
}

impl Grid {
    /// Validates and builds a grid. `cells` has `cols·rows` values, row-major from the bottom
    /// row; each is 0 (obstacle) or a finite value > 0.
    pub fn new(cols: usize, rows: usize, cell_size: f64, cells: Vec<f64>) -> Result<Self> {
        check::count("grid.cols", cols, 1, MAX_SIDE)?;
        check::count("grid.rows", rows, 1, MAX_SIDE)?;
        check::positive("grid.cellSize", cell_size)?;
        check::bounded("grid.cellSize", cell_size, MAX_CELL_SIZE)?;
        if cells.len() != cols * rows {
            return Err(Error::invalid(format!(
                "grid.cells must have cols·rows = {}·{} = {} values (got {})",
                cols,
                rows,
                cols * rows,
                cells.len()
            )));
        }
        for (i, &v) in cells.iter().enumerate() {
            let name = format!("grid.cells[{i}] (col {}, row {})", i % cols, i / cols);
            check::non_negative(&name, v)?;
            check::bounded(&name, v, MAX_VALUE)?;
        }
        Ok(Self { cols, rows, cell_size, cells })
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Cell side d.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }
    /// The cell values, row-major from the bottom row.
    pub fn values(&self) -> &[f64] {
        &self.cells
    }
    /// Number of cells.
    pub fn len(&self) -> usize {
        self.cells.len()
    }
    /// Never true: a grid has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Whether `c` lies on the grid.
    pub fn contains(&self, c: Cell) -> bool {
        c.col < self.cols && c.row < self.rows
    }

    /// Row-major index of a cell on the grid.
    pub fn index(&self, c: Cell) -> usize {
        c.row * self.cols + c.col
    }

    /// The cell of a row-major index.
    pub fn cell(&self, index: usize) -> Cell {
        Cell::new(index % self.cols, index / self.cols)
    }

    /// The value of a cell (0 for an obstacle or a cell off the grid).
    pub fn value(&self, c: Cell) -> f64 {
        if self.contains(c) {
            self.cells.get(self.index(c)).copied().unwrap_or(0.0)
        } else {
            0.0
        }
    }

    /// Whether a cell is on the grid and free.
    pub fn is_free(&self, c: Cell) -> bool {
        self.value(c) > 0.0
    }

    /// The largest cell value over the free cells (0 when all are obstacles).
    pub fn max_value(&self) -> f64 {
        self.cells.iter().copied().fold(0.0, f64::max)
    }

    /// The smallest value over the free cells (0 when all are obstacles).
    pub fn min_free_value(&self) -> f64 {
        let m = self.cells.iter().copied().filter(|&v| v > 0.0).fold(f64::INFINITY, f64::min);
        if m.is_finite() {
            m
        } else {
            0.0
        }
    }

    /// The neighbour of `c` in direction `d`, if it lies on the grid (free or not).
    pub fn step(&self, c: Cell, d: Dir) -> Option<Cell> {
        let n = match d {
            Dir::East => Cell::new(c.col.checked_add(1)?, c.row),
            Dir::North => Cell::new(c.col, c.row.checked_add(1)?),
            Dir::West => Cell::new(c.col.checked_sub(1)?, c.row),
            Dir::South => Cell::new(c.col, c.row.checked_sub(1)?),
        };
        self.contains(n).then_some(n)
    }

    /// The free 4-neighbours of `c`, counter-clockwise from east.
    pub fn free_neighbors(&self, c: Cell) -> impl Iterator<Item = Cell> + '_ {
        Dir::ALL.into_iter().filter_map(move |d| self.step(c, d)).filter(|&n| self.is_free(n))
    }

    /// The direction from `a` to an adjacent `b` (`None` when they are not 4-adjacent).
    pub fn dir(a: Cell, b: Cell) -> Option<Dir> {
        match (b.col as i64 - a.col as i64, b.row as i64 - a.row as i64) {
            (1, 0) => Some(Dir::East),
            (0, 1) => Some(Dir::North),
            (-1, 0) => Some(Dir::West),
            (0, -1) => Some(Dir::South),
            _ => None,
        }
    }

    /// The box `[x_min, x_max, y_min, y_max]` of a cell.
    pub fn cell_box(&self, c: Cell) -> [f64; 4] {
        let d = self.cell_size;
        [c.col as f64 * d, (c.col + 1) as f64 * d, c.row as f64 * d, (c.row + 1) as f64 * d]
    }

    /// The centre of a cell.
    pub fn center(&self, c: Cell) -> (f64, f64) {
        let d = self.cell_size;
        ((c.col as f64 + 0.5) * d, (c.row as f64 + 0.5) * d)
    }

    /// The cell containing the point (a point on a shared edge goes to the upper/right cell;
    /// `None` off the grid).
    pub fn cell_at(&self, x: f64, y: f64) -> Option<Cell> {
        if !(x.is_finite() && y.is_finite()) || x < 0.0 || y < 0.0 {
            return None;
        }
        let d = self.cell_size;
        let (c, r) = ((x / d).floor() as usize, (y / d).floor() as usize);
        // The far boundary belongs to the last cell.
        let c = if c == self.cols && x <= self.cols as f64 * d { c - 1 } else { c };
        let r = if r == self.rows && y <= self.rows as f64 * d { r - 1 } else { r };
        let cell = Cell::new(c, r);
        self.contains(cell).then_some(cell)
    }

    /// Whether a point lies in a free cell (points on a shared edge count as free when either
    /// side is free), to within `tol`.
    pub fn point_free(&self, x: f64, y: f64, tol: f64) -> bool {
        [(0.0, 0.0), (tol, 0.0), (-tol, 0.0), (0.0, tol), (0.0, -tol)]
            .iter()
            .any(|(dx, dy)| self.cell_at(x + dx, y + dy).is_some_and(|c| self.is_free(c)))
    }
}

/// The shared edge between two adjacent cells, oriented by the direction of travel `dir`
/// (from `from` into `to`). The tangential coordinate `s ∈ [0, d]` runs along `t` = `dir` turned
/// left, from the edge's right end `origin` (spec §3.4, local frames).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// The cell left behind.
    pub from: Cell,
    /// The cell entered.
    pub to: Cell,
    /// Direction of travel (the edge normal).
    pub dir: Dir,
    /// The right end of the edge (s = 0).
    pub origin: (f64, f64),
    /// Edge length d.
    pub len: f64,
}

impl Edge {
    /// The edge from `a` into the adjacent `b` (`None` when they are not 4-adjacent).
    pub fn between(grid: &Grid, a: Cell, b: Cell) -> Option<Edge> {
        let dir = Grid::dir(a, b)?;
        let [x0, x1, y0, y1] = grid.cell_box(a);
        let origin = match dir {
            Dir::East => (x1, y0),
            Dir::North => (x1, y1),
            Dir::West => (x0, y1),
            Dir::South => (x0, y0),
        };
        Some(Edge { from: a, to: b, dir, origin, len: grid.cell_size() })
    }

    /// The tangent `t` (the normal turned left).
    pub fn tangent(&self) -> (f64, f64) {
        self.dir.left().unit()
    }

    /// Normal coordinate of a point relative to the edge line (> 0 beyond the edge).
    pub fn normal_coord(&self, x: f64, y: f64) -> f64 {
        let (nx, ny) = self.dir.unit();
        (x - self.origin.0) * nx + (y - self.origin.1) * ny
    }

    /// Tangential coordinate s of a point.
    pub fn tangential(&self, x: f64, y: f64) -> f64 {
        let (tx, ty) = self.tangent();
        (x - self.origin.0) * tx + (y - self.origin.1) * ty
    }

    /// The point at tangential coordinate s.
    pub fn point(&self, s: f64) -> (f64, f64) {
        let (tx, ty) = self.tangent();
        (self.origin.0 + s * tx, self.origin.1 + s * ty)
    }
}
