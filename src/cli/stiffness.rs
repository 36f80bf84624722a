//! `ejecta stiffness --mass --radius --vmax --overlap [--steps-per-contact]`.

use super::{InputError, Outcome};
use ejecta::model::{StiffnessInput, stiffness_utility};

/// pkdgrav's stiffness utility (demparams.c; S12 Eqs. 4–5).
#[derive(clap::Args)]
pub struct Args {
    /// Mass of the most energetic particle (kg), e.g. 1.63e-4 for a 5-mm glass bead.
    #[arg(long)]
    mass: f64,
    /// Its radius (m), e.g. 2.5e-3.
    #[arg(long)]
    radius: f64,
    /// Largest expected speed (m/s), e.g. 11.
    #[arg(long)]
    vmax: f64,
    /// Largest tolerated overlap as a fraction of the radius (dimensionless), e.g. 0.015.
    #[arg(long)]
    overlap: f64,
    /// Steps per contact duration (dimensionless).
    #[arg(long, default_value_t = 30.0)]
    steps_per_contact: f64,
    /// Gravity for the static criterion (m/s²).
    #[arg(long, default_value_t = 9.81)]
    gravity: f64,
    /// Column height for the static criterion (m).
    #[arg(long, default_value_t = 0.15)]
    height: f64,
    /// Packing fraction for the static criterion (dimensionless).
    #[arg(long, default_value_t = 0.62)]
    packing: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<Outcome, InputError> {
    for (name, v) in [
        ("--mass", a.mass),
        ("--radius", a.radius),
        ("--vmax", a.vmax),
        ("--overlap", a.overlap),
        ("--steps-per-contact", a.steps_per_contact),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(anyhow::anyhow!("{name} must be positive, got {v}").into());
        }
    }
    if !(a.gravity >= 0.0 && a.height >= 0.0 && a.packing >= 0.0 && a.packing <= 1.0) {
        return Err(anyhow::anyhow!("--gravity and --height must be ≥ 0 and --packing in [0, 1]").into());
    }
    let r = stiffness_utility(&StiffnessInput {
        mass: a.mass,
        radius: a.radius,
        v_max: a.vmax,
        overlap: a.overlap,
        steps_per_contact: a.steps_per_contact,
        gravity: a.gravity,
        height: a.height,
        packing: a.packing,
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        println!("k_n (kinetic criterion m (v/(f R))^2)   {:.6e} N/m", r.kn_kinetic);
        println!("k_n (static criterion g phi rho H R/f)  {:.6e} N/m", r.kn_static);
        println!("k_n                                     {:.6e} N/m", r.kn);
        println!("k_t = 2/7 k_n                           {:.6e} N/m", r.kt);
        println!("contact duration pi sqrt(m/(2 k_n))     {:.6e} s", r.contact_duration);
        println!("time step (duration / {})              {:.6e} s", a.steps_per_contact, r.time_step);
        println!("sound speed 2R / duration               {:.6e} m/s", r.sound_speed);
    }
    Ok(Outcome::Ok)
}
