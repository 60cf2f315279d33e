// Named physical constants and the default material values pamtk's cores share (SI units).
#ifndef pamtk_PhysicalConstants_h
#define pamtk_PhysicalConstants_h

namespace pamtk
{
/// The vacuum permittivity eps0 [F/m] (CODATA 2018).
constexpr double VacuumPermittivity = 8.8541878128e-12;
/// Blood density [kg/m^3] (the paper's, openBF's and svOneDSolver's 1.06 g/cm^3 rounded as the
/// paper rounds it).
constexpr double BloodDensity = 1050.0;
/// Blood's dynamic viscosity [Pa s] (4 cP, the paper's).
constexpr double BloodViscosity = 0.004;
}

#endif
