//! Stable sorting by an `f64` key with one instantiation of std's sort.
//!
//! `slice::sort_by` is generic over the element type and the comparison closure, so every call
//! site with its own closure compiles its own copy of the sort (about 7 KB of wasm each). The
//! planners sort small lists of candidates by a cost; here the sort itself runs once, on
//! (key, index) pairs, and the elements are moved into that order.

/// The indices of `keys` in ascending order of [`f64::total_cmp`]; equal keys keep their order.
pub fn ascending(keys: &[f64]) -> Vec<usize> {
    let mut idx: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
    idx.sort_by(|a, b| a.0.total_cmp(&b.0));
    idx.into_iter().map(|(_, i)| i).collect()
}

/// Sort `v` by `key` (ascending, [`f64::total_cmp`]), stably: the same order as
/// `v.sort_by(|a, b| key(a).total_cmp(&key(b)))`.
pub fn sort_by_key<T>(v: &mut Vec<T>, key: impl Fn(&T) -> f64) {
    let order = ascending(&v.iter().map(key).collect::<Vec<f64>>());
    let mut slots: Vec<Option<T>> = v.drain(..).map(Some).collect();
    v.extend(order.into_iter().filter_map(|i| slots[i].take()));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorts_stably_as_sort_by_does() {
        let mut v: Vec<(f64, u32)> = vec![(3.0, 0), (-0.0, 1), (1.0, 2), (0.0, 3), (1.0, 4), (f64::INFINITY, 5), (-2.5, 6), (1.0, 7)];
        let mut w = v.clone();
        w.sort_by(|a, b| a.0.total_cmp(&b.0));
        sort_by_key(&mut v, |x| x.0);
        assert_eq!(v, w);
        assert_eq!(v.iter().map(|x| x.1).collect::<Vec<_>>(), [6, 1, 3, 2, 4, 7, 0, 5]);
        assert_eq!(ascending(&[]), Vec::<usize>::new());
    }
}
