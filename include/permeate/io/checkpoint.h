// Checkpoints of an unsteady run (Simulation control/Checkpoint interval,
// Resume; doc/reliability.md).
//
// A checkpoint is a directory OUT/checkpoint-<step>/ with
//   mesh, mesh.info, mesh_fixed.data   the p4est mesh with the solution and
//                                       its two older time levels attached
//                                       (NavierStokesSolver::save_checkpoint)
//   state.bin                          everything else, written by rank 0:
//                                       time stepping, DEM, coupling,
//                                       refinement band, writers' positions
// It is written as checkpoint-<step>.partial and renamed when complete, so
// a run killed while writing leaves the previous checkpoints intact; the
// newest two are kept.
#pragma once

#include <permeate/core/binary_stream.h>

#include <mpi.h>

#include <optional>
#include <string>

namespace permeate
{
  class CheckpointStore
  {
  public:
    CheckpointStore(const std::string &output_directory, MPI_Comm comm);

    /// A fresh, empty directory for the checkpoint of @p step (collective).
    std::string
    begin(unsigned int step) const;

    /// Writes the state file of the checkpoint begun with begin() (rank 0),
    /// publishes the checkpoint by renaming its directory, and removes all
    /// but the newest two. Collective.
    void
    commit(unsigned int       step,
           const BinaryOut   &state,
           const std::string &fingerprint) const;

    struct Checkpoint
    {
      std::string  directory;
      unsigned int step;
    };

    /// The newest complete checkpoint in the output directory, if any.
    std::optional<Checkpoint>
    newest() const;

    /// The state file of @p checkpoint, checked: a permeate checkpoint,
    /// complete (checksum), of the scene with @p fingerprint.
    BinaryIn
    read_state(const Checkpoint  &checkpoint,
               const std::string &fingerprint) const;

    /// The p4est mesh file of a checkpoint directory.
    static std::string
    mesh_file(const std::string &directory)
    {
      return directory + "/mesh";
    }

  private:
    std::string directory;
    MPI_Comm    comm;
  };

  /// Removes every checkpoint directory from @p output_directory (a fresh
  /// run must not leave an earlier run's checkpoints to be resumed from).
  void
  remove_checkpoints(const std::string &output_directory);
} // namespace permeate
