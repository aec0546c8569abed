// `rotordrop plot` on a folder whose run changed the model with --set: the
// bending moment figure marks the bearings where the run had them (from the
// folder's resolved_model.xml), not where the model file has them.

#include <gtest/gtest.h>

#include <string>

#include "AppTestSupport.h"

namespace {

using namespace rotordrop::app_test;

TEST(PlotCommand, TheMomentFigureMarksTheBearingsWhereTheRunHadThem) {
  const fs::path dir = scratch("plot_resolved_positions");
  const fs::path model = dir / "shaft.xml";
  writeText(model, R"(<rotordrop format="1">
  <material name="steel" youngs_modulus="210 GPa" shear_modulus="81 GPa" density="7850"/>
  <rotor name="shaft" max_element_length="50 mm"/>
  <section rotor="shaft" length="400 mm" outer_diameter="100 mm" material="steel"/>
  <magnetic_bearing name="amb_a" rotor="shaft" position="0" stiffness="1e7" damping="1e3"/>
  <magnetic_bearing name="amb_b" rotor="shaft" position="400 mm" stiffness="1e7" damping="1e3"/>
  <failure elements="amb_a amb_b" time="5 ms"/>
  <simulation end_time="10 ms" output_interval="1e-4" beam_moments="on"/>
</rotordrop>)");
  const fs::path out = dir / "results";
  const Outcome run = runApp("run " + model.string() +
                             " --engine direct --quiet --set amb_b.position=350mm --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Outcome plot = runApp("plot " + out.string());
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  const std::string script = readText(out / "bending_moment_figure.gp");
  // The bearing's mark: an arrow at its axial position in mm.
  EXPECT_NE(script.find(" from 350, graph 0"), std::string::npos) << script;
  EXPECT_EQ(script.find(" from 400, graph 0"), std::string::npos) << script;
}

}  // namespace
