// A cell's [drive] and the wall keys of its [gas], read as pbrt's Create(parameters) reads a
// shape: each wall law reads and validates its own keys, a key that does not apply to the law is
// refused with what it applies to, and the resolved scene writes back only the keys that apply.
#pragma once

#include <string>
#include <toml++/toml.h>

#include "app/scene/param_reader.h"
#include "sim/drive.h"
#include "sim/kernel.h"

namespace app {

// [drive] of a cell of height lz: the law, b and T (every law: they set V_e = 4b/T), then the
// law's own keys; mode ("rigid", the only one).
void read_drive(Section& d, double lz, sim::DriveParams& p, std::string& mode);

// The law's keys of [gas]: e_wall (not for thermal walls, which re-emit), wall_rest_speed (moving
// walls only); the checks between gas and drive.
void read_wall_keys(Section& gas, Section& drive, sim::GasParams& g, sim::DriveParams& d);

// [gravity] of a cell: g, the acceleration along the cell's axis (negative: towards the lower
// wall), or gamma, the drive's dimensionless acceleration Γ = b ω² / |g| (ω = 2π / T, moving walls
// only), which sets g = -b ω² / Γ. Read after the drive, before the gas (the guard applies to
// fixed walls under gravity).
void read_gravity(Section& gravity, const sim::DriveParams& d, sim::GasParams& g);
// The resolved [gravity]: its g, or nothing without gravity (the scene is then as before).
void add_gravity(toml::table& t, const sim::GasParams& g);

// The resolved [drive], with the law's keys only; and the wall keys of the resolved [gas].
toml::table drive_table(const sim::DriveParams& d, const std::string& mode);
void add_wall_keys(toml::table& gas, const sim::GasParams& g, const sim::DriveParams& d);

// The paper's short name of a drive: "ST Sym", "ST Nsym", "BP Sym", "BP Nsym", else the law's name.
std::string paper_drive_name(const sim::DriveParams& d);

}  // namespace app
