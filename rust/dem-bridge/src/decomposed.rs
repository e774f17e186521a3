//! The engine's calls for one rank of a decomposed run: the solver's
//! transport (OpenFOAM's Pstream, through `dem::Transport`) seen as the
//! engine's, and the hand-over of particles between ranks.

use crate::{ffi, Engine};
use std::pin::Pin;

/// The solver's transport seen as the engine's.
struct FoamTransport<'a>(Pin<&'a mut ffi::Transport>);

// SAFETY: the engine calls its transport only from the thread that called
// finalise_decomposed or evolve_decomposed (that thread is one of the DEM
// threads of a decomposed run, see Scene::finalise_decomposed); the C++
// object never crosses to another thread.
unsafe impl Send for FoamTransport<'_> {}

impl dem_core::Transport for FoamTransport<'_> {
    fn rank(&self) -> usize {
        self.0.my_rank()
    }
    fn ranks(&self) -> usize {
        self.0.n_ranks()
    }
    fn min(&mut self, local: f64) -> f64 {
        self.0.as_mut().min_over_ranks(local)
    }
    fn max(&mut self, local: f64) -> f64 {
        self.0.as_mut().max_over_ranks(local)
    }
    fn exchange(&mut self, send: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let (flat, counts) = flattened(send);
        let (mut recv, mut recv_counts) = (Vec::new(), Vec::new());
        self.0
            .as_mut()
            .exchange(&flat, &counts, &mut recv, &mut recv_counts);
        split(&recv, &recv_counts)
    }
    fn exchange_sized(&mut self, send: &[Vec<f64>], recv_counts: &[usize]) -> Vec<Vec<f64>> {
        let (flat, counts) = flattened(send);
        let mut recv = Vec::new();
        self.0
            .as_mut()
            .exchange_sized(&flat, &counts, recv_counts, &mut recv);
        split(&recv, recv_counts)
    }
}

/// The buffers for each rank as one flat buffer and their lengths.
fn flattened(send: &[Vec<f64>]) -> (Vec<f64>, Vec<usize>) {
    (send.concat(), send.iter().map(Vec::len).collect())
}

/// A flat buffer cut into the parts of `counts` (a part the buffer is too
/// short for comes back empty; the transport sends what it counts).
fn split(flat: &[f64], counts: &[usize]) -> Vec<Vec<f64>> {
    let mut at = 0;
    counts
        .iter()
        .map(|&n| {
            let part = flat.get(at..at + n).map_or_else(Vec::new, <[f64]>::to_vec);
            at += n;
            part
        })
        .collect()
}

impl Engine {
    pub(crate) fn finalise_decomposed(
        &mut self,
        transport: Pin<&mut ffi::Transport>,
    ) -> Result<(), String> {
        self.scene
            .finalise_decomposed(&mut FoamTransport(transport))
            .map_err(|e| e.to_string())
    }

    pub(crate) fn evolve_decomposed(
        &mut self,
        duration_s: f64,
        transport: Pin<&mut ffi::Transport>,
    ) -> Result<(), String> {
        self.scene
            .evolve_decomposed(duration_s, &mut FoamTransport(transport))
            .map_err(|e| e.to_string())
    }

    pub(crate) fn pack_particles(&self, ids: &[i64]) -> Vec<f64> {
        self.scene.pack_particles(ids)
    }

    pub(crate) fn unpack_particles(&mut self, records: &[f64], wanted: &[i64]) -> Vec<i64> {
        self.scene.unpack_particles(records, wanted)
    }

    pub(crate) fn hand_over_particles(&mut self, ids: &[i64]) -> usize {
        self.scene.hand_over_ids(ids)
    }

    pub(crate) fn take_halo_traffic(&mut self) -> ffi::HaloTraffic {
        let c = self.scene.take_halo_counts();
        ffi::HaloTraffic {
            ghosts: c.ghosts as u64,
            messages: c.messages,
            bytes: c.bytes,
            steps: c.steps,
        }
    }
}
