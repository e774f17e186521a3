//! Coupling to a gas phase solved elsewhere (by OpenFOAM in rigidDemFoam).
//!
//! Once per fluid step the flow solver hands over, for each particle, the
//! gas velocity, the pressure gradient and the void fraction at its position
//! ([`GasState`]). The drag coefficient K of each particle is then frozen for
//! the fluid step while the slip `u − v` is re-evaluated at every DEM
//! sub-step; the pressure-gradient force `−V_p grad p` is constant over it.
//! The drag impulse each particle receives is summed exactly as the
//! integrator applies it, so the flow solver can take the same momentum out
//! of the gas. After the gas solve the particles receive the implicit part of
//! the drag, `K (u_new − u_old) dt`, which the gas equation carried
//! implicitly: gas and particles then exchange the same momentum to round-off
//! (see [`crate::Scene::apply_drag_correction`]).

pub mod drag;

pub use drag::{DragModel, GasProperties, DRAG_MODELS};

use crate::config::{ConfigError, ConfigErrorKind, DictSource};
use crate::math::{Real, Vec3};
use serde::Deserialize;

/// The `gas` dictionary of `constant/demProperties`: its presence switches
/// the gas phase on.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct GasSettings {
    /// Drag law: `ErgunWenYu`, `DiFelice` or `Beetstra`.
    pub drag_model: String,
    /// Whether particles feel `−V_p grad p` (default yes; it carries buoyancy).
    #[serde(default = "yes", deserialize_with = "crate::config::switch")]
    pub pressure_gradient_force: bool,
    /// How the gas velocity reaches a particle: `cell` (host-cell value) or
    /// `cellPoint` (OpenFOAM's cell-point interpolation, as DPMFoam uses for
    /// U) (default cellPoint). The pressure gradient and the void fraction
    /// are always the host cell's (the gas equation's own split of grad p).
    #[serde(default = "default_interpolation")]
    pub interpolation: String,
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
    pub method: String,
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
fn default_interpolation() -> String {
    "cellPoint".into()
}
fn default_void_method() -> String {
    "hostCell".into()
}
fn default_minimum() -> Real {
    0.3
}

/// Interpolation schemes for gas quantities at particles.
pub const INTERPOLATIONS: &[&str] = &["cell", "cellPoint"];
/// Void-fraction methods.
pub const VOID_FRACTION_METHODS: &[&str] = &["diffusion", "hostCell"];

/// The checked `gas` settings.
#[derive(Clone, Debug)]
pub struct GasCoupling {
    /// Drag law.
    pub drag: DragModel,
    /// The settings as read (names for the adapter).
    pub settings: GasSettings,
    /// Density and viscosity of the gas (set by the flow solver).
    pub properties: Option<GasProperties>,
}

fn unknown(src: &DictSource, path: &str, name: &str, valid: &[&str]) -> ConfigError {
    src.error(
        path,
        ConfigErrorKind::UnknownModel {
            name: name.to_string(),
            valid: valid.iter().map(|s| s.to_string()).collect(),
        },
    )
}

impl GasCoupling {
    /// Check the `gas` dictionary.
    pub fn from_settings(settings: GasSettings, src: &DictSource) -> Result<Self, ConfigError> {
        let drag = DRAG_MODELS
            .iter()
            .find(|(n, _)| *n == settings.drag_model)
            .map(|(_, m)| *m)
            .ok_or_else(|| {
                let names: Vec<&str> = DRAG_MODELS.iter().map(|(n, _)| *n).collect();
                unknown(src, "gas.dragModel", &settings.drag_model, &names)
            })?;
        if !INTERPOLATIONS.contains(&settings.interpolation.as_str()) {
            return Err(unknown(
                src,
                "gas.interpolation",
                &settings.interpolation,
                INTERPOLATIONS,
            ));
        }
        let vf = &settings.void_fraction;
        if !VOID_FRACTION_METHODS.contains(&vf.method.as_str()) {
            return Err(unknown(
                src,
                "gas.voidFraction.method",
                &vf.method,
                VOID_FRACTION_METHODS,
            ));
        }
        if !(vf.minimum > 0.0 && vf.minimum < 1.0) {
            return Err(src.bad_value(
                "gas.voidFraction.minimum",
                format!(
                    "{} is not allowed: it must be in (0, 1) (random close packing is about 0.36)",
                    vf.minimum
                ),
            ));
        }
        match (vf.method.as_str(), vf.smoothing_length) {
            ("diffusion", None) => {
                return Err(src.error(
                    "gas.voidFraction.smoothingLength",
                    ConfigErrorKind::MissingEntry,
                ))
            }
            ("diffusion", Some(l)) if !(l > 0.0 && l.is_finite()) => {
                return Err(src.bad_value(
                    "gas.voidFraction.smoothingLength",
                    format!("{l} is not allowed: it must be > 0 [m]"),
                ))
            }
            ("hostCell", Some(_)) => {
                return Err(src.bad_value(
                    "gas.voidFraction.smoothingLength",
                    "is used by method diffusion only; remove it or set method diffusion",
                ))
            }
            _ => {}
        }
        Ok(Self {
            drag,
            settings,
            properties: None,
        })
    }

    /// One line for the log.
    pub fn describe(&self) -> String {
        let vf = &self.settings.void_fraction;
        let smoothing = vf
            .smoothing_length
            .map_or(String::new(), |l| format!(" over {l:e} m"));
        let gas = self.properties.map_or(String::new(), |g| {
            format!(
                ", gas density {} kg/m^3, viscosity {:e} Pa s",
                g.density, g.viscosity
            )
        });
        format!(
            "drag {}, pressure-gradient force {}, interpolation {}, void fraction {}{} (minimum {}){}",
            self.drag.name(),
            if self.settings.pressure_gradient_force { "on" } else { "off" },
            self.settings.interpolation,
            vf.method,
            smoothing,
            vf.minimum,
            gas
        )
    }
}

/// What the gas does to one particle over a fluid step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GasState {
    /// Gas velocity at the particle [m/s].
    pub gas_velocity: Vec3,
    /// Drag coefficient K [kg/s], frozen for the fluid step.
    pub drag_coefficient: Real,
    /// Pressure-gradient force −V_p grad p [N], constant over the fluid step.
    pub pressure_force: Vec3,
    /// Drag force K (u − v) [N] contained in the particle's current force.
    pub drag_force: Vec3,
    /// Drag impulse [N s] received since the gas state was set.
    pub drag_impulse: Vec3,
}

/// Momentum the gas gave the particles over the last fluid step, summed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GasMomentum {
    /// Drag impulse [N s], including the implicit correction.
    pub drag: Vec3,
    /// Pressure-gradient impulse [N s].
    pub pressure: Vec3,
}

/// Add each particle's drag (with the slip at the current velocity) and
/// pressure-gradient force to `force`, remembering the drag part (for a run
/// of particles: the pair pass closes its blocks with it).
pub fn add_gas_forces(gas: &mut [GasState], vel: &[Vec3], force: &mut [Vec3]) {
    for ((g, v), f) in gas.iter_mut().zip(vel).zip(force.iter_mut()) {
        g.drag_force = (g.gas_velocity - v) * g.drag_coefficient;
        *f += g.drag_force + g.pressure_force;
    }
}
