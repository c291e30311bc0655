#pragma once
// The seakeeping run's output files (docs/outputs.md): RAOs, added mass and damping,
// exciting forces (CSV) and the run's summary with its conventions (JSON).
#include <iosfwd>
#include <nlohmann/json.hpp>

#include "motions/seakeeping_run.hpp"

namespace seakeep {

/// variant,heading_deg,omega_rad_s,omega_e_rad_s,omega_nd,lambda_over_L,tau,mode,
/// amplitude_nd,phase_deg (then amplitude_si, unit): one row per computed frequency and
/// mode; skipped frequencies are listed in the `#` header with the reason.
void write_raos_csv(std::ostream& out, const SeakeepingRun& run, const std::string& title);

/// variant,omega_e_rad_s,radiating_mode,influenced_mode,added_mass,damping about the
/// centre of gravity, SI; one block of 36 rows per encounter frequency solved.
void write_coefficients_csv(std::ostream& out, const SeakeepingRun& run, const std::string& title);

/// variant,heading_deg,omega_rad_s,omega_e_rad_s,mode,amplitude,phase_deg: exciting force
/// and moment about the centre of gravity per metre of wave amplitude.
void write_excitation_csv(std::ostream& out, const SeakeepingRun& run, const std::string& title);

/// Conventions, variants with their base flows and grids, skipped frequencies, timings.
nlohmann::ordered_json seakeeping_summary_json(const SeakeepingRun& run);

/// The name of a mode, 0..5: surge, sway, heave, roll, pitch, yaw.
const char* mode_name(int mode);

}  // namespace seakeep
