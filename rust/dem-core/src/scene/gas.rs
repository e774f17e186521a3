//! The scene's side of the gas coupling: the gas properties and state at
//! the particles, the implicit drag correction and the momentum exchanged.

use super::{Scene, StepError};
use crate::coupling::{GasCoupling, GasMomentum, GasProperties};
use crate::math::{Real, Vec3};

impl Scene {
    /// Whether the scene is coupled to a gas phase (`gas` in the dictionary).
    pub fn gas(&self) -> Option<&GasCoupling> {
        self.gas.as_ref()
    }

    /// Density [kg/m^3] and dynamic viscosity [Pa s] of the gas.
    pub fn set_gas_properties(&mut self, properties: GasProperties) -> Result<(), StepError> {
        let Some(gas) = self.gas.as_mut() else {
            return Err(StepError::Setup(format!(
                "{}: the scene has no gas dictionary",
                self.src.file
            )));
        };
        let valid = |x: Real| x > 0.0 && x.is_finite();
        if !(valid(properties.density) && valid(properties.viscosity)) {
            return Err(StepError::Setup(format!(
                "gas density {} kg/m^3 and viscosity {} Pa s must be > 0",
                properties.density, properties.viscosity
            )));
        }
        gas.properties = Some(properties);
        Ok(())
    }

    /// The gas at each particle for the coming fluid step, in the current
    /// particle order: velocity [m/s], pressure gradient [Pa/m] and void
    /// fraction [-]. Freezes each particle's drag coefficient at the current
    /// slip and restarts the impulse sums.
    pub fn set_gas_state(
        &mut self,
        gas_velocity: &[Vec3],
        pressure_gradient: &[Vec3],
        void_fraction: &[Real],
    ) -> Result<(), StepError> {
        let time = self.time;
        let run_error = |message: String| StepError::Run { time, message };
        let Some(gas) = self.gas.as_ref() else {
            return Err(run_error("set_gas_state on a scene without gas".into()));
        };
        let Some(properties) = gas.properties else {
            return Err(run_error("set_gas_state before set_gas_properties".into()));
        };
        let p = &mut self.particles;
        let n = p.len();
        if gas_velocity.len() != n || pressure_gradient.len() != n || void_fraction.len() != n {
            return Err(run_error(format!(
                "gas state for {} / {} / {} particles, the engine has {n}",
                gas_velocity.len(),
                pressure_gradient.len(),
                void_fraction.len()
            )));
        }
        for i in 0..n {
            let (u, grad, eps) = (gas_velocity[i], pressure_gradient[i], void_fraction[i]);
            if !(eps > 0.0 && eps <= 1.0) {
                return Err(run_error(format!(
                    "particle {}: void fraction {eps} outside (0, 1]",
                    p.id[i]
                )));
            }
            if !(u.iter().chain(grad.iter()).all(|x| x.is_finite())) {
                return Err(run_error(format!(
                    "particle {}: non-finite gas velocity {u:?} or pressure gradient {grad:?}",
                    p.id[i]
                )));
            }
            let d = 2.0 * p.radius[i];
            let slip = (u - p.vel[i]).norm();
            let g = &mut p.gas[i];
            // take the old gas forces out of the force the next half kick applies
            p.force[i] -= g.drag_force + g.pressure_force;
            g.gas_velocity = u;
            g.drag_coefficient = gas
                .settings
                .drag_model
                .coefficient(d, eps, slip, &properties);
            g.pressure_force = if gas.settings.pressure_gradient_force {
                -grad * (std::f64::consts::PI / 6.0 * d * d * d)
            } else {
                Vec3::zeros()
            };
            g.drag_force = (u - p.vel[i]) * g.drag_coefficient;
            g.drag_impulse = Vec3::zeros();
            p.force[i] += g.drag_force + g.pressure_force;
        }
        self.gas_interval = 0.0;
        Ok(())
    }

    /// The implicit part of the drag, after the gas solve: each particle
    /// receives `K (u_new − u_old) dt`, with `gas_velocity_change` [m/s] the
    /// change of the gas velocity the gas equation used for it (current
    /// order) and `dt` [s] the fluid step.
    pub fn apply_drag_correction(
        &mut self,
        gas_velocity_change: &[Vec3],
        dt: Real,
    ) -> Result<(), StepError> {
        let p = &mut self.particles;
        if !p.has_gas() || gas_velocity_change.len() != p.len() {
            return Err(StepError::Run {
                time: self.time,
                message: format!(
                    "drag correction for {} particles, the engine has {} (gas {})",
                    gas_velocity_change.len(),
                    p.len(),
                    p.has_gas()
                ),
            });
        }
        for (i, du) in gas_velocity_change.iter().enumerate() {
            let impulse = du * (p.gas[i].drag_coefficient * dt);
            if !self.settings.particles.fixed {
                p.vel[i] += impulse / p.mass[i];
            }
            p.gas[i].drag_impulse += impulse;
        }
        Ok(())
    }

    /// Sums of what the gas gave the particles since the gas state was set.
    pub fn gas_momentum(&self) -> GasMomentum {
        let mut m = GasMomentum::default();
        for g in &self.particles.gas {
            m.drag += g.drag_impulse;
            m.pressure += g.pressure_force * self.gas_interval;
        }
        m
    }
}
