#include "FrequencyGroups.h"

#include "AlgebraicMultigrid.h"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
std::string Broadcast(std::string text, int root)
{
  int length = int(text.size());
  MPI_Bcast(&length, 1, MPI_INT, root, MPI_COMM_WORLD);
  text.resize(std::size_t(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, root, MPI_COMM_WORLD);
  return text;
}

void Broadcast(std::vector<double>& values, int root)
{
  long long n = static_cast<long long>(values.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD);
  values.resize(std::size_t(n));
  // In chunks: MPI counts are ints.
  const long long chunk = 1LL << 30;
  for (long long start = 0; start < n; start += chunk)
    MPI_Bcast(
      values.data() + start, int(std::min(chunk, n - start)), MPI_DOUBLE, root, MPI_COMM_WORLD);
}

/// Complex values as their (real, imaginary) doubles, `width` per item.
template <typename Item, typename Flatten, typename Restore>
void BroadcastItems(
  std::vector<Item>& items, int root, int width, const Flatten& flatten, const Restore& restore)
{
  std::vector<double> flat;
  for (const Item& item : items)
    flatten(item, flat);
  Broadcast(flat, root);
  items.resize(flat.size() / std::size_t(width));
  for (std::size_t i = 0; i < items.size(); ++i)
    restore(&flat[i * std::size_t(width)], items[i]);
}

void BroadcastComplex(std::vector<Complex>& values, int root)
{
  BroadcastItems(
    values, root, 2,
    [](const Complex& c, std::vector<double>& out)
    {
      out.push_back(c.real());
      out.push_back(c.imag());
    },
    [](const double* in, Complex& c) {
      c = { in[0], in[1] };
    });
}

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

SweepResult RunSweepInFrequencyGroups(const TetMesh& mesh, const std::vector<Electrode>& electrodes,
  const std::map<int, MaterialProperty>& materials, const SweepOptions& options, int groups,
  const std::function<void(double)>& progress)
{
  if (groups <= 1)
    return RunSweep(mesh, electrodes, materials, options, progress);
  const auto [rank, size] = WorldRankAndSize();
  if (size == 1)
    return RunSweep(mesh, electrodes, materials, options, progress);
  // Every rank holds the same input, so every rank throws these alike.
  if (groups != size)
    throw std::invalid_argument("FrequencyGroups " + std::to_string(groups) + " with " +
      std::to_string(size) +
      " ranks: a group of several ranks needs the distributed solve, which pamtk does not have "
      "yet; give as many groups as ranks (FrequencyGroups " +
      std::to_string(size) + ") or 1.");
  const int nF = int(options.Frequencies.size());
  if (nF < size)
    throw std::invalid_argument("FrequencyGroups " + std::to_string(groups) + " for " +
      std::to_string(nF) + " frequencies: each group needs one at least; run at most " +
      std::to_string(nF) + " ranks, or fewer groups.");
  std::array<double, 7> low = Signature(mesh, electrodes, options), high = low;
  MPI_Allreduce(MPI_IN_PLACE, low.data(), int(low.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, high.data(), int(high.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (low != high)
    throw std::invalid_argument(
      "FrequencyGroups needs the whole mesh, electrodes and frequencies on every rank, and the " +
      std::to_string(size) +
      " ranks hold different ones (pvbatch gives each rank a piece of the data): read the whole "
      "mesh on every rank (e.g. python3 -m pamtk bioimpedance under mpirun), or leave "
      "FrequencyGroups at 1.");

  // Rank r solves the r-th contiguous block; the one holding FieldFrequency keeps its fields.
  auto blockStart = [&](int r) { return int((long long)r * nF / size); };
  const int first = blockStart(rank), last = blockStart(rank + 1);
  const int field = std::clamp(options.FieldFrequency, 0, nF - 1);
  int owner = 0;
  while (blockStart(owner + 1) <= field)
    ++owner;
  SweepOptions local = options;
  local.Frequencies.assign(options.Frequencies.begin() + first, options.Frequencies.begin() + last);
  local.FieldFrequency = rank == owner ? field - first : 0;
  SweepResult mine;
  int kind = 0; // 1: invalid_argument, 2: another error
  std::string message;
  try
  {
    mine = RunSweep(mesh, electrodes, materials, local, progress);
  }
  catch (const std::invalid_argument& e)
  {
    kind = 1;
    message = e.what();
  }
  catch (const std::exception& e)
  {
    kind = 2;
    message = e.what();
  }
  int failed = kind != 0 ? rank : size;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (failed < size)
  {
    MPI_Bcast(&kind, 1, MPI_INT, failed, MPI_COMM_WORLD);
    message = Broadcast(message, failed);
    message = "On rank " + std::to_string(failed) + " of " + std::to_string(size) + ": " + message;
    if (kind == 1)
      throw std::invalid_argument(message);
    throw std::runtime_error(message);
  }

  // The rows of every block, in rank (so frequency) order.
  SweepResult result;
  result.Pairs = mine.Pairs;
  const std::size_t pairs = result.Pairs.size(), width = 8 + 2 * pairs;
  std::vector<double> packed;
  for (const FrequencyResult& row : mine.Rows)
  {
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

  // The fields, the ground and the electrodes' areas from the rank that solved FieldFrequency.
  if (rank == owner)
  {
    result.Field = std::move(mine.Field);
    result.FieldConductivity = std::move(mine.FieldConductivity);
    result.ElectrodeArea = mine.ElectrodeArea;
  }
  FieldSolution& f = result.Field;
  BroadcastComplex(f.Potential, owner);
  BroadcastComplex(f.ElectrodePotential, owner);
  BroadcastComplex(result.FieldConductivity, owner);
  BroadcastItems(
    f.Current, owner, 6,
    [](const std::array<Complex, 3>& j, std::vector<double>& out)
    {
      for (const Complex& c : j)
        out.insert(out.end(), { c.real(), c.imag() });
    },
    [](const double* in, std::array<Complex, 3>& j)
    {
      for (std::size_t d = 0; d < 3; ++d)
        j[d] = { in[2 * d], in[2 * d + 1] };
    });
  Broadcast(result.ElectrodeArea, owner);
  std::vector<double> scalars = { f.RelativeResidual, double(f.Iterations),
    double(static_cast<int>(f.Method)), f.GroundCurrent, f.AssemblySeconds, f.PreconditionerSeconds,
    f.SolveSeconds, double(mine.Ground) };
  Broadcast(scalars, owner);
  f.RelativeResidual = scalars[0];
  f.Iterations = int(scalars[1]);
  f.Method = static_cast<KrylovMethod>(int(scalars[2]));
  f.GroundCurrent = scalars[3];
  f.AssemblySeconds = scalars[4];
  f.PreconditionerSeconds = scalars[5];
  f.SolveSeconds = scalars[6];
  result.Ground = int(scalars[7]);
  result.SetupSeconds = mine.SetupSeconds;
  MPI_Allreduce(MPI_IN_PLACE, &result.SetupSeconds, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return result;
}
}
