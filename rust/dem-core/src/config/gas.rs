//! The `gas` dictionary of a scene: the gas phase's coupling settings.
//!
//! The physics they select lives in [`crate::coupling`].

use super::choice;
use crate::math::Real;
use serde::Deserialize;

/// The `gas` dictionary of `constant/demProperties`: its presence switches
/// the gas phase on.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct GasSettings {
    /// Drag law: `ErgunWenYu`, `DiFelice` or `Beetstra`.
    pub drag_model: DragModel,
    /// Whether particles feel `−V_p grad p` (default yes; it carries buoyancy).
    #[serde(default = "yes", deserialize_with = "crate::config::switch")]
    pub pressure_gradient_force: bool,
    /// How the gas velocity reaches a particle: `cell` (host-cell value) or
    /// `cellPoint` (OpenFOAM's cell-point interpolation, as DPMFoam uses for
    /// U) (default cellPoint). The pressure gradient and the void fraction
    /// are always the host cell's (the gas equation's own split of grad p).
    #[serde(default = "default_interpolation")]
    pub interpolation: Interpolation,
    /// How particle volume becomes a void-fraction field.
    #[serde(default)]
    pub void_fraction: VoidFractionSettings,
}

/// The `gas.voidFraction` dictionary.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct VoidFractionSettings {
    /// `hostCell` (each particle's volume in the cell holding its centre) or
    /// `diffusion` (then smoothed by implicit diffusion over `smoothingLength`)
    /// (default hostCell).
    #[serde(default = "default_void_method")]
    pub method: VoidFractionMethod,
    /// Smallest void fraction allowed [-]; solid volume beyond it is moved to
    /// neighbouring cells, conserving it (default 0.3).
    #[serde(default = "default_minimum")]
    pub minimum: Real,
    /// Diffusion length [m] of method `diffusion` (required there).
    #[serde(default)]
    pub smoothing_length: Option<Real>,
}

impl Default for VoidFractionSettings {
    fn default() -> Self {
        Self {
            method: default_void_method(),
            minimum: default_minimum(),
            smoothing_length: None,
        }
    }
}

fn yes() -> bool {
    true
}
fn default_interpolation() -> Interpolation {
    Interpolation::CellPoint
}
fn default_void_method() -> VoidFractionMethod {
    VoidFractionMethod::HostCell
}
fn default_minimum() -> Real {
    0.3
}

choice! {
    /// How the gas velocity reaches a particle (`gas.interpolation`).
    pub enum Interpolation {
        /// The host cell's value.
        Cell = "cell",
        /// OpenFOAM's cell-point interpolation (as DPMFoam uses for U).
        CellPoint = "cellPoint",
    }
}

choice! {
    /// How particle volume becomes a void-fraction field (`gas.voidFraction.method`).
    pub enum VoidFractionMethod {
        /// Host cell, then smoothed by implicit diffusion over `smoothingLength`.
        Diffusion = "diffusion",
        /// Each particle's volume in the cell holding its centre.
        HostCell = "hostCell",
    }
}

choice! {
    /// The drag laws, by dictionary name (`gas.dragModel`).
    pub enum DragModel {
        /// Beetstra, van der Hoef & Kuipers (2007), from lattice-Boltzmann
        /// simulations of monodisperse arrays (extends Koch & Hill 2001).
        Beetstra = "Beetstra",
        /// Di Felice (1994): single-sphere drag times eps^(−chi), chi(Re).
        DiFelice = "DiFelice",
        /// Ergun (1952) below eps = 0.8, Wen & Yu (1966) above: the Gidaspow
        /// switch as used by Bokkers et al. (2004).
        ErgunWenYu = "ErgunWenYu",
    }
}
