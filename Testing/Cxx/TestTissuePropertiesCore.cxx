// Gabriel et al.'s (1996) Cole-Cole model on the shipped table: known values at 50 kHz.
#include "TissueProperties.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

using namespace pamtk::bioimpedance;

namespace
{
const std::string Table = PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv";
}

TEST(TissueProperties, MuscleAtFiftyKilohertz)
{
  const auto tissues = ReadColeColeTable(Table);
  ASSERT_EQ(tissues.size(), 44u); // the rows of the shipped table
  const std::complex<double> sigma = ComplexConductivity(tissues.at("Muscle"), 50e3);
  const double epsR = sigma.imag() / (2.0 * M_PI * 50e3 * VacuumPermittivity);
  const double phase = -std::atan(sigma.imag() / sigma.real()) * 180.0 / M_PI;
  std::cout << "measured: muscle at 50 kHz sigma " << sigma.real() << " S/m, eps_r " << epsR
            << ", impedance phase " << phase << " deg\n";
  // The figure: a muscle box at 50 kHz has the phase -atan(w eps0 eps_r / sigma) =
  // -4.56 deg.
  EXPECT_NEAR(phase, -4.56, 0.01);
}

TEST(TissueProperties, LimitsAndDrySkin)
{
  const auto tissues = ReadColeColeTable(Table);
  const ColeCole& blood = tissues.at("Blood");
  // Far above every relaxation eps* tends to eps_inf; the ionic term sets Re sigma at low f.
  EXPECT_NEAR(RelativePermittivity(blood, 1e15).real(), blood.EpsInfinity, 1e-3);
  EXPECT_NEAR(ComplexConductivity(blood, 1.0).real(), blood.SigmaIonic, 0.01 * blood.SigmaIonic);
  // Dry skin is almost purely capacitive at 50 kHz (why the preconditioner must not be built
  // from Re sigma alone).
  const std::complex<double> skin = ComplexConductivity(tissues.at("Skin (Dry)"), 50e3);
  std::cout << "measured: dry skin at 50 kHz sigma* = " << skin.real() << " + j " << skin.imag()
            << " S/m\n";
  EXPECT_GT(skin.imag(), 10.0 * skin.real());
  EXPECT_NEAR(skin.real(), 7e-5, 0.5e-5); // the figure: sigma 7e-5 S/m
  EXPECT_THROW(ComplexConductivity(blood, 0.0), std::invalid_argument);
}

TEST(TissueProperties, BadTablesAreAnError)
{
  EXPECT_THROW(ReadColeColeTable("/nonexistent.tsv"), std::invalid_argument);
  const std::string bad = PAMTK_TEST_OUTPUT_DIR "/bad_colecole.tsv";
  std::ofstream(bad) << "tissue\tef\nMuscle\t4.0\tx\n"; // too few columns
  EXPECT_THROW(ReadColeColeTable(bad), std::invalid_argument);
  std::ofstream(bad)
    << "Muscle\t4.0x\t50\t7.2\t0.1\t7000\t353\t0.1\t0.2\t1e6\t318\t0.1\t2.5e7\t2.27\t0\n";
  EXPECT_THROW(ReadColeColeTable(bad), std::invalid_argument); // "4.0x" is no number
}
