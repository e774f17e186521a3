//! A stable counting sort, in threads by ranges of keys.
//!
//! The pair list's build sorts the pairs found by their first particle.
//! Done serially, that sort and the runs' sort by partner would not share
//! between threads at all. Here each task owns a range of keys: it counts, then places, the
//! items whose keys fall in its range, reading only the parts of the input
//! whose keys can reach it (each part's lowest and highest key are found
//! first; the search's parts hold neighbouring particles). The items come
//! out in key order, and in input order within a key: the same as a serial
//! counting sort, for any number of threads.

use rayon::prelude::*;
use std::ops::Range;

/// The items of `parts` (read part after part) sorted by `key` (below
/// `n_keys`), stably, into `sorted`, with the start of each key's run in
/// `start` (`n_keys + 1` entries, the number of items last). Each range of
/// keys is then passed to `finish` with its runs (`start` of its keys and
/// the items of those runs), to be worked on in the same task.
pub fn sort_by_key<T, K, F>(
    parts: &[&[T]],
    n_keys: usize,
    key: K,
    sorted: &mut Vec<T>,
    start: &mut Vec<u32>,
    finish: F,
) where
    T: Copy + Default + Send + Sync,
    K: Fn(&T) -> usize + Sync,
    F: Fn(Range<usize>, &[u32], &mut [T]) + Sync,
{
    // a range for each thread: each task reads the parts that reach into
    // its range, most of them once (on one thread, a serial sort)
    let ranges = KeyRanges {
        n_keys,
        count: rayon::current_num_threads().clamp(1, n_keys.max(1)),
    };
    let bounds = key_bounds(parts, &key, ranges.count);
    let reaching = |keys: Range<usize>| {
        parts
            .iter()
            .zip(&bounds)
            .filter(move |(_, &(lo, hi))| lo < keys.end && keys.start <= hi)
            .map(|(part, _)| *part)
    };
    // each range's counts, then their starts within the range
    start.clear();
    start.resize(n_keys + 1, 0);
    let totals = count_keys(&ranges, &mut start[1..], |keys, counts| {
        for part in reaching(keys.clone()) {
            for item in part.iter() {
                let k = key(item);
                if keys.contains(&k) {
                    counts[k - keys.start] += 1;
                }
            }
        }
    });
    let offset = make_starts_absolute(&ranges, &mut start[1..], &totals);
    let n_items = offset[ranges.count - 1] + totals[ranges.count - 1];
    debug_assert_eq!(
        n_items,
        parts.iter().map(|p| p.len()).sum::<usize>(),
        "every key below n_keys"
    );
    // each range's items into its own part of the sorted list
    sorted.clear();
    sorted.resize(n_items, T::default());
    let start = &*start;
    let mut outs = Vec::with_capacity(ranges.count);
    let mut rest = &mut sorted[..];
    for total in &totals {
        let (out, tail) = std::mem::take(&mut rest).split_at_mut(*total);
        outs.push(out);
        rest = tail;
    }
    outs.into_par_iter().enumerate().for_each(|(r, out)| {
        let keys = ranges.keys(r);
        let base = offset[r];
        let mut next: Vec<usize> = start[keys.clone()]
            .iter()
            .map(|&s| s as usize - base)
            .collect();
        for part in reaching(keys.clone()) {
            for item in part.iter() {
                let k = key(item);
                if keys.contains(&k) {
                    let place = &mut next[k - keys.start];
                    out[*place] = *item;
                    *place += 1;
                }
            }
        }
        finish(keys.clone(), &start[keys.start..keys.end + 1], out);
    });
}

/// The keys cut in `count` ranges, one a task.
#[derive(Clone, Copy)]
struct KeyRanges {
    n_keys: usize,
    count: usize,
}

impl KeyRanges {
    /// Where range `r` starts.
    fn cut(&self, r: usize) -> usize {
        r * self.n_keys / self.count
    }

    /// The keys of range `r`.
    fn keys(&self, r: usize) -> Range<usize> {
        self.cut(r)..self.cut(r + 1)
    }
}

/// Each part's lowest and highest key, so that a range reads only the parts
/// that reach into it (on one thread, not needed: every part reaches).
fn key_bounds<T: Sync>(
    parts: &[&[T]],
    key: &(impl Fn(&T) -> usize + Sync),
    ranges: usize,
) -> Vec<(usize, usize)> {
    if ranges > 1 {
        parts
            .par_iter()
            .map(|part| {
                part.iter()
                    .map(key)
                    .fold((usize::MAX, 0), |(lo, hi), k| (lo.min(k), hi.max(k)))
            })
            .collect()
    } else {
        vec![(0, usize::MAX); parts.len()]
    }
}

/// Each range's counts of its keys into `ends` (one entry a key) by
/// `count(keys, counts)`, turned into the end of each key's run within the
/// range; returns each range's number of items.
fn count_keys(
    ranges: &KeyRanges,
    ends: &mut [u32],
    count: impl Fn(Range<usize>, &mut [u32]) + Sync,
) -> Vec<usize> {
    let mut totals = vec![0usize; ranges.count];
    split_at_cuts(ends, ranges.count, |r| ranges.cut(r))
        .into_par_iter()
        .zip(totals.par_iter_mut())
        .enumerate()
        .for_each(|(r, (counts, total))| {
            count(ranges.keys(r), counts);
            let mut sum = 0;
            for c in counts.iter_mut() {
                sum += *c;
                *c = sum;
            }
            *total = sum as usize;
        });
    totals
}

/// Each range's offset in the sorted list, then every run's end in `ends`
/// made absolute. Returns the offsets.
fn make_starts_absolute(ranges: &KeyRanges, ends: &mut [u32], totals: &[usize]) -> Vec<usize> {
    let mut offset = vec![0usize; ranges.count];
    debug_assert!(totals.iter().sum::<usize>() <= u32::MAX as usize);
    for r in 1..ranges.count {
        offset[r] = offset[r - 1] + totals[r - 1];
    }
    split_at_cuts(ends, ranges.count, |r| ranges.cut(r))
        .into_par_iter()
        .zip(offset.par_iter())
        .for_each(|(counts, &o)| {
            for c in counts {
                *c += o as u32;
            }
        });
    offset
}

/// `values` cut where the ranges of keys `cut(r)..cut(r + 1)` start.
fn split_at_cuts<V>(
    values: &mut [V],
    ranges: usize,
    cut: impl Fn(usize) -> usize,
) -> Vec<&mut [V]> {
    let mut parts = Vec::with_capacity(ranges);
    let mut rest = values;
    for r in 0..ranges {
        let (part, tail) = std::mem::take(&mut rest).split_at_mut(cut(r + 1) - cut(r));
        parts.push(part);
        rest = tail;
    }
    parts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::SplitMix64;

    /// Against a stable sort of the whole input, on one to three threads,
    /// with keys that cluster by part (as the grid's and the list's do) and
    /// keys spread anywhere; each range is finished once with its runs.
    #[test]
    fn sorts_as_a_stable_sort_does() {
        let mut rng = SplitMix64::new(5);
        for spread in [false, true] {
            let n_keys = 1000;
            let items: Vec<(usize, usize)> = (0..5000)
                .map(|i| {
                    let near = i / 5 + (rng.next_unit() * 30.0) as usize;
                    let k = if spread {
                        (rng.next_unit() * n_keys as f64) as usize
                    } else {
                        near
                    };
                    (k.min(n_keys - 1), i)
                })
                .collect();
            let parts: Vec<&[(usize, usize)]> = items.chunks(256).collect();
            let mut expected = items.clone();
            expected.sort_by_key(|x| x.0);
            for threads in 1..=3 {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .expect("a pool");
                let (mut sorted, mut start) = (Vec::new(), Vec::new());
                let finished = std::sync::Mutex::new(Vec::new());
                pool.install(|| {
                    sort_by_key(
                        &parts,
                        n_keys,
                        |x| x.0,
                        &mut sorted,
                        &mut start,
                        |keys, runs, out| {
                            assert_eq!(runs.len(), keys.len() + 1);
                            assert_eq!((runs[keys.len()] - runs[0]) as usize, out.len());
                            assert!(out.iter().all(|x| keys.contains(&x.0)));
                            finished.lock().unwrap().push(keys);
                        },
                    )
                });
                assert_eq!(sorted, expected, "{threads} threads");
                for k in 0..n_keys {
                    let run = &sorted[start[k] as usize..start[k + 1] as usize];
                    assert!(run.iter().all(|x| x.0 == k));
                }
                let mut finished = finished.into_inner().unwrap();
                finished.sort_by_key(|r| r.start);
                assert_eq!(finished.len(), threads);
                assert_eq!(finished.iter().map(|r| r.len()).sum::<usize>(), n_keys);
            }
        }
    }
}
