// Google Benchmark of one right-hand-side evaluation of the paper rig (case B
// after the drop, in contact): the general direct formulation against the
// minimal hand-coded loop of the same equations.

#include <benchmark/benchmark.h>

#include "MinimalPaperRig.h"
#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/model/ModelReader.h"

namespace {

using namespace rotordrop;

ModelDescription caseB() {
  return readModelFile(std::string(ROTORDROP_MODELS_DIR) + "/cases/B_journal_lost_Kb1e7_Cb200.xml");
}

// A state in contact at both races and the bore, sliding.
void pressIn(double* positions) {
  positions[0] = 2.6e-4;  // M1 x
  positions[3] = 3.1e-4;  // M2 x
  positions[6] = 2.6e-4;  // M3 x
}

void DirectFormulationRhs(benchmark::State& state) {
  const ModelDescription m = caseB();
  direct::DirectFormulation f(m);
  f.failElement("amb1");
  f.failElement("amb3");
  f.failElement("jb");
  Eigen::VectorXd y = f.initialState(), dy(f.stateSize());
  pressIn(y.data());
  for (auto _ : state) {
    f.derivatives(0, y, dy);
    benchmark::DoNotOptimize(dy.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(DirectFormulationRhs);

void MinimalLoopRhs(benchmark::State& state) {
  const ModelDescription m = caseB();
  benchmarks::MinimalPaperRig rig(m);
  rig.setDropped();
  auto y = rig.initialState(), dy = y;
  pressIn(y.data());
  for (auto _ : state) {
    rig.rates(y, dy);
    benchmark::DoNotOptimize(dy.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(MinimalLoopRhs);

}  // namespace

BENCHMARK_MAIN();
