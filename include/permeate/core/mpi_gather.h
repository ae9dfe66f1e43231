// Gathers of plain arrays over MPI: every process's entries, concatenated
// in rank order (deterministic), with MPI_Allgatherv / MPI_Gatherv on the
// bytes. deal.II's Utilities::MPI::all_gather() and gather() serialise
// any object with boost and compress it with zlib; for the hundreds of
// thousands of numbers of an operator change per step that cost ten times
// the step's merge itself (the D = 5 um pore with 15 particles at two
// ranks, 2026-12-24: "change merge" 50 ms a step against 5 ms at one rank).
// A ground-floor header: MPI and the standard library only.
#pragma once

#include <mpi.h>

#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace permeate
{
  namespace mpi_internal
  {
    /// Byte counts and displacements of every process's part.
    inline void
    byte_layout(const std::size_t local_bytes,
                const MPI_Comm    comm,
                std::vector<int> &counts,
                std::vector<int> &displacements,
                const bool        everyone,
                const int         root = 0)
    {
      int n_processes = 1;
      MPI_Comm_size(comm, &n_processes);
      if (local_bytes
          > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("permeate: an MPI gather of more than 2 GB "
                                 "from one process");
      const int mine = static_cast<int>(local_bytes);
      counts.assign(n_processes, 0);
      if (everyone)
        MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
      else
        MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm);
      displacements.assign(n_processes, 0);
      long total = 0;
      for (int p = 0; p < n_processes; ++p)
      {
        displacements[p] = static_cast<int>(total);
        total += counts[p];
      }
      if (total > std::numeric_limits<int>::max())
        throw std::runtime_error("permeate: an MPI gather of more than 2 GB");
    }

    /// Every process's entries of @p local concatenated in rank order, on
    /// every process (@p everyone) or on @p root only (elsewhere empty).
    template <typename T>
    std::vector<T>
    concatenate(const std::vector<T> &local,
                const MPI_Comm        comm,
                const bool            everyone,
                const int             root)
    {
      static_assert(std::is_trivially_copyable_v<T>,
                    "permeate's MPI gathers: plain data only");
      int n_processes = 1, rank = 0;
      MPI_Comm_size(comm, &n_processes);
      MPI_Comm_rank(comm, &rank);
      if (n_processes == 1)
        return local;
      std::vector<int> counts, displacements;
      byte_layout(
        local.size() * sizeof(T), comm, counts, displacements, everyone, root);
      std::vector<T> all;
      if (everyone || rank == root)
        all.resize((displacements.back() + static_cast<long>(counts.back()))
                   / sizeof(T));
      const int   bytes = static_cast<int>(local.size() * sizeof(T));
      const void *send  = local.data();
      void       *recv  = all.data();
      const int  *rc = counts.data(), *rd = displacements.data();
      // clang-format off
      if (everyone)
        MPI_Allgatherv(send, bytes, MPI_BYTE, recv, rc, rd, MPI_BYTE, comm);
      else
        MPI_Gatherv(send, bytes, MPI_BYTE, recv, rc, rd, MPI_BYTE, root, comm);
      // clang-format on
      return all;
    }
  } // namespace mpi_internal

  /// Every process's entries of @p local, concatenated in rank order, on
  /// every process (collective).
  template <typename T>
  std::vector<T>
  all_gather_concatenated(const std::vector<T> &local, const MPI_Comm comm)
  {
    return mpi_internal::concatenate(local, comm, true, 0);
  }

  /// The same on process @p root only (elsewhere empty; collective).
  template <typename T>
  std::vector<T>
  gather_concatenated(const std::vector<T> &local,
                      const MPI_Comm        comm,
                      const int             root = 0)
  {
    return mpi_internal::concatenate(local, comm, false, root);
  }
} // namespace permeate
