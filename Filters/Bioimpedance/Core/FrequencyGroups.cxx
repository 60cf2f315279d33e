#include "FrequencyGroups.h"

#include "AlgebraicMultigrid.h"
#include "ProcessGroup.h"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
/// Sizes and sums of the problem, to tell whether every rank holds the same one.
std::array<double, 7> Signature(
  const TetMesh& mesh, const std::vector<Electrode>& electrodes, const SweepOptions& options)
{
  double indices = 0.0, coordinates = 0.0, materials = 0.0, faces = 0.0, frequencies = 0.0;
  for (const auto& tet : mesh.Tets)
    for (int v : tet)
      indices += v;
  for (const auto& p : mesh.Points)
    coordinates += p[0] + 2.0 * p[1] + 3.0 * p[2];
  for (int m : mesh.Materials)
    materials += m;
  for (const auto& e : electrodes)
    for (const auto& f : e)
      faces += f[0] + f[1] + f[2];
  for (double f : options.Frequencies)
    frequencies += f;
  return { double(mesh.Points.size()), double(mesh.Tets.size()), indices, coordinates, materials,
    faces, frequencies };
}
}

std::pair<int, int> WorldRankAndSize()
{
  EnsureMpi();
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return { rank, size };
}

std::string FirstErrorOnAnyRank(const std::string& error)
{
  const auto world = ProcessGroup::World();
  const auto [failed, failure] = world->LowestFailure({ error.empty() ? 0 : 1, error });
  if (failed == world->Size())
    return "";
  return "On rank " + std::to_string(failed) + " of " + std::to_string(world->Size()) + ": " +
    failure.Message;
}

SweepResult RunSweepInFrequencyGroups(TetMesh mesh, const std::vector<Electrode>& electrodes,
  const std::map<int, MaterialProperty>& materials, const SweepOptions& options, int groups,
  const std::function<void(double)>& progress)
{
  const auto [rank, size] = WorldRankAndSize();
  if (size == 1)
    return RunSweep(std::move(mesh), electrodes, materials, options, progress);
  groups = std::max(groups, 1);
  // Every rank holds the same input, so every rank throws these alike.
  if (size % groups != 0)
    throw std::invalid_argument("FrequencyGroups " + std::to_string(groups) + " with " +
      std::to_string(size) +
      " ranks: the groups need the same number of ranks each; give a divisor of " +
      std::to_string(size) + " (1: every rank on each frequency, " + std::to_string(size) +
      ": one rank per group).");
  const int nF = int(options.Frequencies.size());
  if (nF < groups)
    throw std::invalid_argument("FrequencyGroups " + std::to_string(groups) + " for " +
      std::to_string(nF) + " frequencies: each group needs one at least; give at most " +
      std::to_string(nF) + " groups.");
  std::array<double, 7> low = Signature(mesh, electrodes, options), high = low;
  MPI_Allreduce(MPI_IN_PLACE, low.data(), int(low.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, high.data(), int(high.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (low != high)
    throw std::invalid_argument(
      "The solve under MPI needs the whole mesh, electrodes and frequencies on every rank, and "
      "the " +
      std::to_string(size) +
      " ranks hold different ones: read the whole mesh on every rank (python3 -m pamtk "
      "bioimpedance under mpirun does), or gather pvbatch's pieces first.");

  // One group: every rank solves every frequency together.
  if (groups == 1)
  {
    SweepOptions all = options;
    all.Group = ProcessGroup::World();
    return RunSweep(std::move(mesh), electrodes, materials, all, progress);
  }
  // Group c (ranks c x perGroup ...) solves the c-th contiguous block; the group holding
  // FieldFrequency keeps its fields, and its first rank passes them on.
  const int perGroup = size / groups, colour = rank / perGroup;
  const bool leader = rank % perGroup == 0;
  auto blockStart = [&](int c) { return int((long long)c * nF / groups); };
  const int first = blockStart(colour), last = blockStart(colour + 1);
  const int field = std::clamp(options.FieldFrequency, 0, nF - 1);
  int owner = 0;
  while (blockStart(owner + 1) <= field)
    ++owner;
  SweepOptions local = options;
  local.Frequencies.assign(options.Frequencies.begin() + first, options.Frequencies.begin() + last);
  local.FieldFrequency = colour == owner ? field - first : 0;
  local.Group = perGroup == 1 ? ProcessGroup::Self() : ProcessGroup::Split(colour);
  SweepResult mine;
  const auto world = ProcessGroup::World();
  world->ThrowLowestFailure(
    Failure::Of([&] { mine = RunSweep(std::move(mesh), electrodes, materials, local, progress); }),
    true);

  // The rows of every block from its group's first rank, in rank (so frequency) order.
  SweepResult result;
  result.Pairs = mine.Pairs;
  const std::size_t pairs = result.Pairs.size(), width = 8 + 2 * pairs;
  std::vector<double> packed;
  for (std::size_t k = 0; leader && k < mine.Rows.size(); ++k)
  {
    const FrequencyResult& row = mine.Rows[k];
    packed.insert(packed.end(),
      { row.Frequency, double(row.Iterations), double(static_cast<int>(row.Method)), row.Residual,
        row.GroundCurrent, row.AssemblySeconds, row.PreconditionerSeconds, row.SolveSeconds });
    for (const Complex& z : row.Impedance)
      packed.insert(packed.end(), { z.real(), z.imag() });
  }
  std::vector<int> counts(static_cast<std::size_t>(size)),
    offsets(static_cast<std::size_t>(size), 0);
  const int count = int(packed.size());
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < size; ++r)
    offsets[std::size_t(r)] = offsets[std::size_t(r - 1)] + counts[std::size_t(r - 1)];
  std::vector<double> all(std::size_t(offsets.back() + counts.back()));
  MPI_Allgatherv(packed.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
    MPI_DOUBLE, MPI_COMM_WORLD);
  for (std::size_t at = 0; at + width <= all.size(); at += width)
  {
    FrequencyResult row;
    const double* v = &all[at];
    row.Frequency = v[0];
    row.Iterations = int(v[1]);
    row.Method = static_cast<KrylovMethod>(int(v[2]));
    row.Residual = v[3];
    row.GroundCurrent = v[4];
    row.AssemblySeconds = v[5];
    row.PreconditionerSeconds = v[6];
    row.SolveSeconds = v[7];
    for (std::size_t p = 0; p < pairs; ++p)
      row.Impedance.push_back({ v[8 + 2 * p], v[9 + 2 * p] });
    result.Rows.push_back(std::move(row));
  }

  // The fields from the first rank of the group that solved FieldFrequency; their solve's
  // figures are its row's. The ground and the electrodes' areas are every rank's own (the same
  // problem everywhere).
  const int source = owner * perGroup;
  if (rank == source)
  {
    result.Field = std::move(mine.Field);
    result.FieldConductivity = std::move(mine.FieldConductivity);
  }
  FieldSolution& f = result.Field;
  world->Broadcast(f.Potential, source);
  world->Broadcast(f.ElectrodePotential, source);
  world->Broadcast(f.Current, source);
  world->Broadcast(result.FieldConductivity, source);
  const FrequencyResult& solved = result.Rows[std::size_t(field)];
  f.RelativeResidual = solved.Residual;
  f.Iterations = solved.Iterations;
  f.Method = solved.Method;
  f.GroundCurrent = solved.GroundCurrent;
  f.AssemblySeconds = solved.AssemblySeconds;
  f.PreconditionerSeconds = solved.PreconditionerSeconds;
  f.SolveSeconds = solved.SolveSeconds;
  result.Ground = mine.Ground;
  result.ElectrodeArea = mine.ElectrodeArea;
  result.SetupSeconds = mine.SetupSeconds;
  result.SetupSeconds = world->Max(result.SetupSeconds);
  return result;
}
}
