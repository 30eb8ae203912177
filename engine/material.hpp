// Micro parameters of the numerical sand (paper Table 2) and the contact-law options.
#pragma once

namespace triax {

// Two readings of eq. 6 circulate; the paper's text (Kn = knA knB/(knA+knB) * r) is the
// default, "full" doubles it (Kn = kn r for equal kn), as some codes implement it.
enum class StiffnessReading { Paper, Full };

struct Material {
  double kn = 9.6e8;        // normal contact stiffness modulus (Pa)
  double alpha = 0.04;      // ks / kn
  double mu_deg = 30.0;     // inter-particle friction angle (deg)
  double beta = 0.12;       // rolling stiffness coefficient, kr = beta Ks r^2
  double eta = 1.0;         // plastic moment coefficient, Mpl = eta r |Fn|
  double density = 2650.0;  // grain density (kg/m^3)
  double damping = 0.3;     // Cundall local non-viscous damping coefficient
  StiffnessReading stiffness_reading = StiffnessReading::Paper;
};

// Walls are smooth by default (paper §8.2). With friction they use the same tangential
// law; rolling resistance at walls is opt-in.
struct WallMaterial {
  double mu_deg = 0.0;
  bool rolling = false;
};

}  // namespace triax
