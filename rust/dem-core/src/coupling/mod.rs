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

pub use drag::GasProperties;

use crate::config::{Allowed, ConfigError, ConfigErrorKind, DictSource, Limit};
pub use crate::config::{GasSettings, VoidFractionMethod};
use crate::math::{Real, Vec3};

/// The checked `gas` settings.
#[derive(Clone, Debug)]
pub struct GasCoupling {
    /// The settings as read: the drag law, and names for the adapter.
    pub settings: GasSettings,
    /// Density and viscosity of the gas (set by the flow solver).
    pub properties: Option<GasProperties>,
}

impl GasCoupling {
    /// Check the `gas` dictionary.
    pub fn from_settings(settings: GasSettings, src: &DictSource) -> Result<Self, ConfigError> {
        let vf = &settings.void_fraction;
        src.check(
            "gas.voidFraction.minimum",
            vf.minimum,
            Allowed::between(Limit::Open(0.0), Limit::Open(1.0)),
            " (random close packing is about 0.36)",
        )?;
        match (vf.method, vf.smoothing_length) {
            (VoidFractionMethod::Diffusion, None) => {
                return Err(src.error(
                    "gas.voidFraction.smoothingLength",
                    ConfigErrorKind::MissingEntry,
                ))
            }
            (VoidFractionMethod::Diffusion, Some(l)) => src.check(
                "gas.voidFraction.smoothingLength",
                l,
                Allowed::POSITIVE,
                " [m]",
            )?,
            (VoidFractionMethod::HostCell, Some(_)) => {
                return Err(src.bad_value(
                    "gas.voidFraction.smoothingLength",
                    "is used by method diffusion only; remove it or set method diffusion",
                ))
            }
            _ => {}
        }
        Ok(Self {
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
            self.settings.drag_model.name(),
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
