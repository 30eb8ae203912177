// Micro parameters of the numerical sand (paper Table 2) and the contact-law options.
#pragma once

namespace triax {

// Two readings of eq. 6 circulate; the paper's text (Kn = knA knB/(knA+knB) * r) is the
// default, "full" doubles it (Kn = kn r for equal kn), as some codes implement it.
enum class StiffnessReading { Paper, Full };

// The normal and tangential sub-models of the contact law (contact_law.hpp). Linear: the
// paper's springs Kn, Ks = alpha Kn (eqs. 5-7). Hertz-Mindlin: Fn = 4/3 E* sqrt(R*) Un^3/2
// and the Mindlin tangential stiffness 8 G* sqrt(R* Un) from the grains' Young's modulus
// and Poisson ratio (LAMMPS granular hertz/material + mindlin_rescale/force). Both share
// the Coulomb cap and the Moment Transfer Law (kr = beta Ks r^2 with the current Ks).
enum class ContactLaw { Linear, HertzMindlin };

struct Material {
  double kn = 9.6e8;        // normal contact stiffness modulus (Pa)
  double alpha = 0.04;      // ks / kn
  double mu_deg = 30.0;     // inter-particle friction angle (deg)
  double beta = 0.12;       // rolling stiffness coefficient, kr = beta Ks r^2
  double eta = 1.0;         // plastic moment coefficient, Mpl = eta r |Fn|
  double density = 2650.0;  // grain density (kg/m^3)
  double damping = 0.3;     // Cundall local non-viscous damping coefficient
  StiffnessReading stiffness_reading = StiffnessReading::Paper;  // linear law only
  ContactLaw contact_law = ContactLaw::Linear;
  // Hertz-Mindlin only (kn, alpha and stiffness_reading are then unused): the grains'
  // elastic constants (quartz: E ~ 70-95 GPa, nu ~ 0.1-0.3).
  double young = 7.0e10;  // Young's modulus of the grain material (Pa)
  double poisson = 0.25;  // Poisson ratio of the grain material
};

// Walls are smooth by default (paper §8.2). With friction they use the same tangential
// law; rolling resistance at walls is opt-in.
struct WallMaterial {
  double mu_deg = 0.0;
  bool rolling = false;
};

}  // namespace triax
