// A frequency sweep shared by the ranks of an MPI job (`mpirun -np N ...`): the ranks split into
// groups of N / G ranks, the frequencies into G contiguous blocks, one per group, each group
// running RunSweep on its block (distributed over the group's ranks when it has several), the
// impedance table gathered in frequency order and the fields of FieldFrequency passed from the
// group that solved it, so that every rank ends with the whole SweepResult. One group: every
// frequency solved by all the ranks together. Plain C++ on MPI_COMM_WORLD.
#ifndef pamtk_FrequencyGroups_h
#define pamtk_FrequencyGroups_h

#include "ImpedanceSweep.h"

namespace pamtk::bioimpedance
{
/// This process's rank and the number of ranks in MPI_COMM_WORLD (MPI initialised when the
/// program has not done it).
std::pair<int, int> WorldRankAndSize();

/// Collective on MPI_COMM_WORLD: "" when no rank's `error` is set, else the lowest failing rank's,
/// prefixed "On rank r of N: ", on every rank (so that all ranks leave together when some
/// fail before the solve's collective calls).
std::string FirstErrorOnAnyRank(const std::string& error);

/// RunSweep with the frequencies split among `groups` groups of MPI_COMM_WORLD's ranks (a job of
/// one rank: RunSweep itself; groups <= 1: one group of every rank). Every rank must hold the
/// same mesh, electrodes and options. Each block starts cold (its own multigrid and warm starts),
/// so a block keeps the frequencies that are neighbours in the list. Throws
/// std::invalid_argument on every rank for a number of groups that does not divide the number
/// of ranks, for ranks holding different meshes (e.g. pvbatch's pieces), and for more groups
/// than frequencies; when a group's sweep fails, every rank throws the error of the lowest
/// failing rank (the same type), after leaving the collective calls together.
/// The mesh's points and tets become the solver's, as in RunSweep.
SweepResult RunSweepInFrequencyGroups(TetMesh mesh, const std::vector<Electrode>& electrodes,
  const std::map<int, MaterialProperty>& materials, const SweepOptions& options, int groups,
  const std::function<void(double)>& progress = {});
}

#endif
