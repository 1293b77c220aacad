//! A scene of obstacles: convex obstacle polygons (a non-convex simple polygon is split into
//! triangles by ear clipping), optional rectangular area bounds, and the separating-axis test
//! between an oriented rectangle ([`Body`]) and an obstacle.

use super::body::Body;
use crate::error::{check, Error, Result};
use crate::geometry::DVec2;

/// Largest accepted coordinate magnitude (m).
pub const COORD_LIMIT: f64 = 1e4;
/// Largest accepted number of obstacles.
pub const MAX_OBSTACLES: usize = 200;
/// Largest accepted number of vertices per obstacle.
pub const MAX_VERTICES: usize = 200;

/// A convex polygon, counter-clockwise, with its outward unit edge normals.
#[derive(Debug, Clone, PartialEq)]
pub struct Convex {
    /// Vertices, counter-clockwise.
    pub vertices: Vec<DVec2>,
    /// `normals[k]` is the outward unit normal of the edge from vertex k to vertex k + 1.
    pub normals: Vec<DVec2>,
    /// `offsets[k] = normals[k] · vertices[k]` (the polygon's extent along that normal).
    pub offsets: Vec<f64>,
    /// Centre of the bounding circle (broad phase).
    pub center: DVec2,
    /// Radius of the bounding circle.
    pub radius: f64,
    /// Index of the obstacle (as given by the caller) this piece comes from.
    pub source: usize,
}

impl Convex {
    fn new(vertices: Vec<DVec2>, source: usize) -> Self {
        let n = vertices.len();
        let mut normals = Vec::with_capacity(n);
        let mut offsets = Vec::with_capacity(n);
        for k in 0..n {
            let e = vertices[(k + 1) % n] - vertices[k];
            let nrm = DVec2::new(e.y, -e.x).normalize();
            normals.push(nrm);
            offsets.push(nrm.dot(vertices[k]));
        }
        let center = vertices.iter().copied().sum::<DVec2>() / n as f64;
        let radius = vertices.iter().map(|v| v.distance(center)).fold(0.0, f64::max);
        Self { vertices, normals, offsets, center, radius, source }
    }

    /// Signed separation between this polygon and the body along the best separating axis:
    /// positive, a lower bound on their distance; negative, minus the penetration depth (the
    /// smallest translation that separates them).
    pub fn gap(&self, body: &Body) -> f64 {
        self.gap_upto(body, f64::INFINITY)
    }

    /// As [`Convex::gap`], but may stop early (returning a value ≥ `enough`) as soon as an
    /// axis separates them by at least `enough`.
    pub fn gap_upto(&self, body: &Body, enough: f64) -> f64 {
        let mut best = f64::NEG_INFINITY;
        for (n, off) in self.normals.iter().zip(&self.offsets) {
            let lo = body.corners.iter().map(|c| n.dot(*c)).fold(f64::INFINITY, f64::min);
            best = best.max(lo - off);
            if best >= enough {
                return best;
            }
        }
        for axis in body.axes {
            // The body's extent along ±axis.
            let (mut bmin, mut bmax) = (f64::INFINITY, f64::NEG_INFINITY);
            for c in &body.corners {
                let d = axis.dot(*c);
                bmin = bmin.min(d);
                bmax = bmax.max(d);
            }
            let (mut pmin, mut pmax) = (f64::INFINITY, f64::NEG_INFINITY);
            for v in &self.vertices {
                let d = axis.dot(*v);
                pmin = pmin.min(d);
                pmax = pmax.max(d);
            }
            best = best.max(pmin - bmax).max(bmin - pmax);
        }
        best
    }
}

/// Axis-aligned area bounds that the whole body must stay inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl Bounds {
    /// Smallest distance of a body corner to the bounds' sides (< 0: outside).
    pub fn gap(&self, body: &Body) -> f64 {
        body.corners
            .iter()
            .map(|c| (c.x - self.min.x).min(self.max.x - c.x).min(c.y - self.min.y).min(self.max.y - c.y))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The obstacles and bounds of a planning problem.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Convex pieces of the obstacles.
    pub pieces: Vec<Convex>,
    /// How many obstacles the caller gave.
    pub obstacle_count: usize,
    /// Area bounds the body must stay inside, if any.
    pub bounds: Option<Bounds>,
}

impl Scene {
    /// Validates the polygons (≥ 3 finite vertices, no zero area, simple) and splits
    /// non-convex ones into convex pieces. Obstacles are numbered from 1 in messages.
    pub fn new(obstacles: &[Vec<[f64; 2]>], bounds: Option<([f64; 2], [f64; 2])>) -> Result<Self> {
        check::count("the number of obstacles", obstacles.len(), 0, MAX_OBSTACLES)?;
        let mut pieces = Vec::new();
        for (i, poly) in obstacles.iter().enumerate() {
            let name = format!("obstacle {}", i + 1);
            if poly.len() < 3 || poly.len() > MAX_VERTICES {
                return Err(Error::invalid(format!(
                    "{name} must have between 3 and {MAX_VERTICES} vertices (got {})",
                    poly.len()
                )));
            }
            let mut v = Vec::with_capacity(poly.len());
            for (k, p) in poly.iter().enumerate() {
                let x = check::named(|| format!("{name}, vertex {} x", k + 1), |n| check::bounded(n, p[0], COORD_LIMIT))?;
                let y = check::named(|| format!("{name}, vertex {} y", k + 1), |n| check::bounded(n, p[1], COORD_LIMIT))?;
                v.push(DVec2::new(x, y));
            }
            // Drop repeated consecutive vertices (and a closing copy of the first).
            v.dedup_by(|a, b| a.distance(*b) < 1e-9);
            if v.len() > 1 && v[0].distance(v[v.len() - 1]) < 1e-9 {
                v.pop();
            }
            if v.len() > 3 && self_intersects(&v) {
                return Err(Error::invalid(format!("{name} intersects itself: give a simple polygon")));
            }
            let area = signed_area(&v);
            let size = bbox_size(&v);
            if v.len() < 3 || area.abs() <= 1e-9 * size * size.max(1e-9) {
                return Err(Error::invalid(format!("{name} has no area (its vertices are collinear or repeated)")));
            }
            if area < 0.0 {
                v.reverse();
            }
            if is_convex(&v) {
                pieces.push(Convex::new(v, i));
            } else {
                for tri in ear_clip(&v) {
                    pieces.push(Convex::new(tri.to_vec(), i));
                }
            }
        }
        let bounds = match bounds {
            None => None,
            Some((a, b)) => {
                for (n, x) in [("bounds.min x", a[0]), ("bounds.min y", a[1]), ("bounds.max x", b[0]), ("bounds.max y", b[1])] {
                    check::bounded(n, x, COORD_LIMIT)?;
                }
                if !(b[0] > a[0] && b[1] > a[1]) {
                    return Err(Error::invalid("bounds: max must exceed min in both x and y"));
                }
                Some(Bounds { min: DVec2::new(a[0], a[1]), max: DVec2::new(b[0], b[1]) })
            }
        };
        Ok(Self { pieces, obstacle_count: obstacles.len(), bounds })
    }

    /// Smallest signed gap between the body and the scene (obstacles and bounds), and the
    /// obstacle (0-based source index; `None` for the bounds) where it occurs. Pieces farther
    /// than `cutoff` (by their bounding circles) are skipped and count as `cutoff`.
    pub fn gap(&self, body: &Body, body_radius: f64, cutoff: f64) -> (f64, Option<usize>) {
        let mut best = (f64::INFINITY, None);
        if let Some(b) = &self.bounds {
            best = (b.gap(body), None);
        }
        for p in &self.pieces {
            // Broad phase, two lower bounds of the piece's gap: its bounding circle (compared
            // squared, no square root: the distance of the centres ≥ enough + both radii), then,
            // for a piece much larger than the body, its own edge normals against the body's
            // circle (n·c − offset ≥ n·centre − r at every corner c), which culls long walls the
            // circle cannot (a small piece that passes the circle test rarely passes this one).
            // A piece whose gap is provably ≥ `enough` changes nothing: it cannot lower the
            // minimum, and a gap over the cutoff is reported as the cutoff.
            let enough = cutoff.min(best.0);
            let reach = enough + p.radius + body_radius;
            if reach <= 0.0 || p.center.distance_squared(body.center) >= reach * reach {
                continue;
            }
            let c = body.center;
            let far = |(n, off): (&DVec2, &f64)| n.dot(c) - off - body_radius >= enough;
            if p.radius > 2.0 * body_radius && p.normals.iter().zip(&p.offsets).any(far) {
                continue;
            }
            let g = p.gap_upto(body, enough);
            if g < best.0 {
                best = (g, Some(p.source));
            }
        }
        if best.0 > cutoff {
            best.0 = cutoff;
        }
        best
    }
}

fn signed_area(v: &[DVec2]) -> f64 {
    let n = v.len();
    0.5 * (0..n).map(|k| v[k].perp_dot(v[(k + 1) % n])).sum::<f64>()
}

fn bbox_size(v: &[DVec2]) -> f64 {
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for p in v {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    (hi - lo).max_element()
}

/// Counter-clockwise polygon with every turn a left turn (collinear allowed).
fn is_convex(v: &[DVec2]) -> bool {
    let n = v.len();
    (0..n).all(|k| (v[(k + 1) % n] - v[k]).perp_dot(v[(k + 2) % n] - v[(k + 1) % n]) >= -1e-12)
        && !self_intersects(v)
}

fn segments_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2, d3, d4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

fn self_intersects(v: &[DVec2]) -> bool {
    let n = v.len();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if segments_cross(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]) {
                return true;
            }
        }
    }
    false
}

/// Ear clipping of a simple counter-clockwise polygon into triangles.
fn ear_clip(v: &[DVec2]) -> Vec<[DVec2; 3]> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    let mut out = Vec::new();
    let inside = |p: DVec2, a: DVec2, b: DVec2, c: DVec2| {
        (b - a).perp_dot(p - a) > 0.0 && (c - b).perp_dot(p - b) > 0.0 && (a - c).perp_dot(p - c) > 0.0
    };
    let mut guard = 0;
    while idx.len() > 3 && guard < 10 * v.len() * v.len() {
        guard += 1;
        let n = idx.len();
        let mut clipped = false;
        for k in 0..n {
            let (ia, ib, ic) = (idx[(k + n - 1) % n], idx[k], idx[(k + 1) % n]);
            let (a, b, c) = (v[ia], v[ib], v[ic]);
            if (b - a).perp_dot(c - b) <= 0.0 {
                continue; // reflex or degenerate corner
            }
            if idx.iter().any(|&j| j != ia && j != ib && j != ic && inside(v[j], a, b, c)) {
                continue;
            }
            out.push([a, b, c]);
            idx.remove(k);
            clipped = true;
            break;
        }
        if !clipped {
            break;
        }
    }
    if idx.len() == 3 {
        out.push([v[idx[0]], v[idx[1]], v[idx[2]]]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sat_gap_of_axis_aligned_boxes() {
        let s = Scene::new(&[vec![[5.0, -1.0], [6.0, -1.0], [6.0, 1.0], [5.0, 1.0]]], None).unwrap();
        // Body x from -0.6 to 3.05: gap to x = 5 is 1.95.
        let b = Body::rect(DVec2::ZERO, DVec2::X, -0.6, 3.05, 0.8);
        assert!((s.gap(&b, b.radius(), 1e9).0 - 1.95).abs() < 1e-12);
        let b = Body::rect(DVec2::new(2.5, 0.0), DVec2::X, -0.6, 3.05, 0.8);
        assert!((s.gap(&b, b.radius(), 1e9).0 + 0.55).abs() < 1e-12);
    }

    #[test]
    fn non_convex_is_split() {
        let l = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
        let s = Scene::new(&[l], None).unwrap();
        assert_eq!(s.pieces.len(), 4);
        let area: f64 = s.pieces.iter().map(|p| signed_area(&p.vertices)).sum();
        assert!((area - 3.0).abs() < 1e-12);
    }
}
