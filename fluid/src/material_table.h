// Materials as the passes read them: per-material columns of derived parameters (rest density,
// stiffness of this step, viscosity, mass), plus the rest-lattice kernel sums they are derived from.
#pragma once

#include <vector>

#include "fluid/material_def.h"

namespace fluid {

/// Kernel sums over the neighbours of one particle of the triangular rest lattice (hex_lattice.h)
/// (Clavet's kernels, q = r / h, self excluded).
struct LatticeSums {
    float density = 0.0f;      ///< sum (1 - q)^2: Clavet's density at rest
    float nearDensity = 0.0f;  ///< sum (1 - q)^3: near-density at rest
    float pressureMoment = 0.0f;      ///< sum (1 - q) q: virial weight of pressure
    float nearPressureMoment = 0.0f;  ///< sum (1 - q)^2 q: virial weight of near-pressure
    /// Springs of stiffness k between all lattice neighbours within h give a modulus over density
    /// E / rho = k s^2 C with C = (1/2) sum (r/s)^2 cos^4(theta) (uniaxial strain) [-].
    float springModulus = 0.0f;
};

/// Computes the lattice sums for an interaction radius of radiusOverSpacing spacings.
LatticeSums computeLatticeSums(float radiusOverSpacing);

/// Offset of Clavet's rho0 above the rest density that makes a fluid with near-pressure ratio nr rest
/// at the lattice density. At rest the virial of the pair displacements vanishes:
/// k (rho - rho0) A + nr k rhoNear B = 0, with A and B the pressure moments; so
/// rho0 = rho_rest + nr rhoNear_lattice B / A.
float nearPressureOffset(const LatticeSums& sums, float nearStiffnessRatio);

/// Mean compression |rho/rho0 - 1| of a fluid column of depth D per unit (g D / (k h R)), from the
/// hydrostatic balance of one Gauss-Seidel sweep (derivation in docs/solver.md):
/// error = compressionConstant * g D / (k h R), compressionConstant = 2 / (A rho_lattice).
float compressionConstant(const LatticeSums& sums);

class MaterialTable {
public:
    /// Adds a material resting at restDensity whose pressure vanishes at pressureRestDensity.
    void add(const MaterialDef& def, float spacing, float restDensity, float pressureRestDensity);
    /// Replaces material m's parameters (the same derivation as add).
    void replace(int m, const MaterialDef& def, float spacing, float restDensity, float pressureRestDensity);
    int size() const { return static_cast<int>(defs_.size()); }
    const MaterialDef& def(int m) const { return defs_[static_cast<std::size_t>(m)]; }

    /// Sets every material's stiffness for this step: its own, or autoStiffness when its def says 0;
    /// each lowered to maxStiffness (the stability cap). Returns true if any was lowered.
    bool setStepStiffness(float autoStiffness, float maxStiffness);
    /// True when some material has a nonzero viscosity (the viscosity pass must run).
    bool anyViscous() const;
    /// True when some material forms viscoelastic springs.
    bool anyViscoelastic() const;
    /// True when every material has the same particle mass (pair splits are one half each).
    bool uniformMass() const;
    /// Largest stiffness (1 + nr) k that a material would ask for with the given automatic value.
    float largestRequestedStiffness(float autoStiffness) const;

    // Per-material columns, indexed by MaterialId.
    std::vector<float> restDensity;    ///< density the fluid rests at [-]
    std::vector<float> pressureRest;   ///< Clavet's rho0: restDensity + near-pressure offset [-]
    std::vector<float> stiffness;      ///< k of this step [m/s^2]
    std::vector<float> nearStiffness;  ///< kNear of this step [m/s^2]
    std::vector<float> sigma;          ///< [1/s]
    std::vector<float> beta;           ///< [1/m]
    std::vector<float> mass;           ///< particle mass [kg]
    std::vector<float> friction;       ///< Coulomb coefficient [-]
    std::vector<float> cohesion;       ///< share of Clavet's negative pressure kept [-]
    std::vector<float> gravityScale;   ///< factor on gravity [-]
    std::vector<float> colorMixing;    ///< colour mixing rate [1/s]

    /// True when some material's gravityScale is not 1 (the gravity pass reads materials).
    bool anyGravityScaled() const;
    /// True when some material mixes colours.
    bool anyColorMixing() const;

private:
    std::vector<MaterialDef> defs_;
};

}  // namespace fluid
