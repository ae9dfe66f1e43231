// The sparse direct factorisation; see
// include/permeate/fluid/direct_factorization.h.
#include <permeate/core/mpi_gather.h>
#include <permeate/fluid/direct_factorization.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <Amesos.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_MultiVector.h>
#include <dmumps_c.h>

#include <algorithm>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// MUMPS's job codes and the parameters set here (ICNTL is 1-based in
    /// the MUMPS documentation, 0-based in the C structure).
    constexpr int job_init = -1, job_end = -2, job_analyse = 1,
                  job_factorize = 2, job_solve = 3;
    int &
    icntl(DMUMPS_STRUC_C &id, const int i)
    {
      return id.icntl[i - 1];
    }
    int
    infog(const DMUMPS_STRUC_C &id, const int i)
    {
      return id.infog[i - 1];
    }

    /// One MUMPS solve with the sparse arrays of ICNTL(@p control) = 1
    /// (20: a sparse right-hand side, 30: selected entries of the inverse),
    /// given on the host only (MUMPS refuses them on the other processes,
    /// INFOG(1) = -22) and detached again afterwards.
    void
    sparse_solve(DMUMPS_STRUC_C &mumps,
                 const int       control,
                 const bool      host,
                 int            *column_starts,
                 int            *row_indices,
                 double         *values)
    {
      icntl(mumps, control) = 1;
      mumps.irhs_ptr        = host ? column_starts : nullptr;
      mumps.irhs_sparse     = host ? row_indices : nullptr;
      mumps.rhs_sparse      = host ? values : nullptr;
      mumps.job             = job_solve;
      dmumps_c(&mumps);
      icntl(mumps, control) = 0;
      mumps.irhs_ptr        = nullptr;
      mumps.irhs_sparse     = nullptr;
      mumps.rhs_sparse      = nullptr;
    }

    /// The locally owned rows of @p A as 1-based (row, column, value)
    /// triplets in global numbering.
    void
    local_triplets(const Epetra_CrsMatrix &A,
                   std::vector<int>       &rows,
                   std::vector<int>       &cols,
                   std::vector<double>    &values)
    {
      rows.clear();
      cols.clear();
      values.clear();
      rows.reserve(A.NumMyNonzeros());
      cols.reserve(A.NumMyNonzeros());
      values.reserve(A.NumMyNonzeros());
      for (int r = 0; r < A.NumMyRows(); ++r)
      {
        int     n = 0;
        double *v = nullptr;
        int    *c = nullptr;
        A.ExtractMyRowView(r, n, v, c);
        const int row = A.GRID(r) + 1;
        for (int e = 0; e < n; ++e)
        {
          rows.push_back(row);
          cols.push_back(A.GCID(c[e]) + 1);
          values.push_back(v[e]);
        }
      }
    }
    /// MUMPS's ordering, ICNTL(7): METIS nested dissection when MUMPS has
    /// it. Debian's MUMPS 5.5 is built without METIS and SCOTCH, and then
    /// takes PORD (INFOG(7) = 4, measured 2026-12-20 on the 33 111-DoF D = 5
    /// um pore: 4.20e6 factor entries; AMD 4.26e6, QAMD 4.26e6, AMF 4.27e6,
    /// METIS_NodeND called by us and given as PERM_IN 4.74e6, with equal or
    /// slower solves). The earlier measurement "10% faster than AMD" was
    /// therefore PORD's. PORD is also the slowest to compute (124 ms of
    /// analysis on the 29 645-DoF pore mesh against 30 ms with AMD, AMF or
    /// QAMD, 2026-12-24), which use_ordering_of() avoids.
    constexpr int computed_ordering = 5;
  } // namespace

  struct DirectFactorization::Implementation
  {
    ~Implementation()
    {
      end_mumps();
    }

    void
    end_mumps()
    {
      if (mumps_active)
      {
        mumps.job = job_end;
        dmumps_c(&mumps);
        mumps_active = false;
      }
      analysed = false;
    }

    void
    factorize_mumps(const Epetra_CrsMatrix &A, bool serial, bool transpose);
    void
    solve_mumps(Epetra_MultiVector &x, const Epetra_MultiVector &b) const;
    void
    solve_mumps_sparse(Epetra_MultiVector              &x,
                       const std::vector<unsigned int> &indices,
                       const std::vector<double>       &values) const;
    std::vector<double>
    inverse_entries(const std::vector<unsigned int> &rows,
                    const std::vector<unsigned int> &columns) const;
    /// The gather maps of vectors laid out like @p map (host).
    void
    setup_vector_maps(const Epetra_BlockMap &map) const;
    /// The host's vector scattered to the processes' entries of @p x.
    void
    scatter_solution(Epetra_MultiVector &x) const;
    void
    check(const char *phase) const;

    MPI_Comm comm      = MPI_COMM_NULL;
    bool     serial    = false;
    bool     on_mumps  = false; ///< this process takes part in MUMPS
    bool     use_mumps = false;

    // MUMPS state and the matrix it was given (it keeps pointers to it).
    mutable DMUMPS_STRUC_C mumps{};
    bool                   mumps_active = false; ///< an instance here
    bool                   analysed     = false; ///< on every process
    std::vector<int>       rows, cols;
    std::vector<double>    values;
    int                    n = 0;
    /// The ordering (MUMPS's SYM_PERM, 1-based) of the last analysis, and
    /// the one use_ordering_of() gave for the next (host only).
    std::vector<int> ordering, given_ordering;
    // The right-hand side and solution on the host: the global indices of
    // every process's owned entries, in process order (host only).
    std::vector<int>            vector_indices, vector_counts, vector_offsets;
    int                         n_owned = -1;
    mutable std::vector<double> host_vector;

    // Any other Amesos package.
    std::unique_ptr<Epetra_LinearProblem> problem;
    std::unique_ptr<Amesos_BaseSolver>    amesos;
  };

  void
  DirectFactorization::Implementation::check(const char *phase) const
  {
    // INFOG(1) < 0 is an error; MUMPS gives it to every process it runs
    // on, and the minimum over all processes reaches the others (serial
    // mode), so that every process throws.
    const int status
      = Utilities::MPI::min(on_mumps ? infog(mumps, 1) : 0, comm);
    if (status >= 0)
      return;
    const int detail
      = Utilities::MPI::min(on_mumps ? infog(mumps, 2) : 0, comm);
    std::ostringstream s;
    s << "the direct solver (MUMPS) failed in its " << phase
      << " phase: INFOG(1) = " << status << ", INFOG(2) = " << detail;
    if (status == -10)
      s << " (numerically singular matrix)";
    throw std::runtime_error(s.str());
  }

  void
  DirectFactorization::Implementation::factorize_mumps(
    const Epetra_CrsMatrix &A,
    const bool              serial_mode,
    const bool              transpose)
  {
    const int           rank = Utilities::MPI::this_mpi_process(comm);
    std::vector<int>    r, c;
    std::vector<double> v;
    local_triplets(A, r, c, v);
    if (transpose)
      std::swap(r, c);
    if (serial_mode)
    {
      // The whole matrix on the first process, in process order.
      r = gather_concatenated(r, comm);
      c = gather_concatenated(c, comm);
      v = gather_concatenated(v, comm);
    }
    // A new analysis when the pattern changed (on any process), or the
    // mode or size did.
    bool same = analysed && serial_mode == serial && A.NumGlobalRows() == n
                && r == rows && c == cols;
    same   = !Utilities::MPI::logical_or(!same, comm);
    rows   = std::move(r);
    cols   = std::move(c);
    values = std::move(v);
    n      = A.NumGlobalRows();
    if (!same)
    {
      end_mumps();
      serial   = serial_mode;
      on_mumps = !serial || rank == 0;
      if (on_mumps)
      {
        mumps = DMUMPS_STRUC_C{};
        mumps.comm_fortran
          = static_cast<MUMPS_INT>(MPI_Comm_c2f(serial ? MPI_COMM_SELF : comm));
        mumps.par = 1; // the host works too
        mumps.sym = 0; // unsymmetric
        mumps.job = job_init;
        dmumps_c(&mumps);
        mumps_active     = true;
        icntl(mumps, 1)  = -1; // no messages
        icntl(mumps, 2)  = -1;
        icntl(mumps, 3)  = -1;
        icntl(mumps, 4)  = 0;
        icntl(mumps, 7)  = computed_ordering;
        icntl(mumps, 18) = serial ? 0 : 3; // centralised / distributed
        mumps.n          = n;
      }
      n_owned = -1; // the vector maps are rebuilt
    }
    if (on_mumps)
    {
      if (serial)
      {
        mumps.nnz = rows.size();
        mumps.irn = rows.data();
        mumps.jcn = cols.data();
        mumps.a   = values.data();
      }
      else
      {
        mumps.nnz_loc = rows.size();
        mumps.irn_loc = rows.data();
        mumps.jcn_loc = cols.data();
        mumps.a_loc   = values.data();
      }
    }
    if (!same)
    {
      if (on_mumps)
      {
        // A given ordering (use_ordering_of()) for a matrix of this size.
        const bool given = rank == 0 && given_ordering.size() == std::size_t(n);
        icntl(mumps, 7)  = given ? 1 : computed_ordering;
        mumps.perm_in    = given ? given_ordering.data() : nullptr;
        mumps.job        = job_analyse;
        dmumps_c(&mumps);
        mumps.perm_in = nullptr;
        if (rank == 0 && infog(mumps, 1) >= 0 && mumps.sym_perm != nullptr)
          ordering.assign(mumps.sym_perm, mumps.sym_perm + n);
      }
      check("analysis");
      analysed = true;
    }
    // A given ordering is for this call's analysis only (without one, the
    // pattern's analysis was reused).
    given_ordering.clear();
    // The factorisation, with more workspace when MUMPS asks for it
    // (delayed pivots of the saddle-point matrix can exceed its estimate).
    for (unsigned int attempt = 0;; ++attempt)
    {
      if (on_mumps)
      {
        mumps.job = job_factorize;
        dmumps_c(&mumps);
      }
      const int e = Utilities::MPI::min(on_mumps ? infog(mumps, 1) : 0, comm);
      if ((e == -8 || e == -9 || e == -14 || e == -15) && attempt < 4)
      {
        if (on_mumps)
          icntl(mumps, 14) = 2 * std::max(icntl(mumps, 14), 20);
        continue;
      }
      check("factorisation");
      break;
    }
  }

  void
  DirectFactorization::Implementation::setup_vector_maps(
    const Epetra_BlockMap &map) const
  {
    const int rank    = Utilities::MPI::this_mpi_process(comm);
    const int size    = Utilities::MPI::n_mpi_processes(comm);
    const int local_n = map.NumMyElements();
    if (n_owned == local_n)
      return;
    auto &self = const_cast<Implementation &>(*this);
    // The global indices of every process's entries, on the host.
    std::vector<int> mine(local_n);
    map.MyGlobalElements(mine.data());
    self.vector_counts.assign(size, 0);
    MPI_Gather(
      &local_n, 1, MPI_INT, self.vector_counts.data(), 1, MPI_INT, 0, comm);
    self.vector_offsets.assign(size + 1, 0);
    for (int p = 0; p < size; ++p)
      self.vector_offsets[p + 1]
        = self.vector_offsets[p] + self.vector_counts[p];
    self.vector_indices.resize(rank == 0 ? self.vector_offsets[size] : 0);
    MPI_Gatherv(mine.data(),
                local_n,
                MPI_INT,
                self.vector_indices.data(),
                self.vector_counts.data(),
                self.vector_offsets.data(),
                MPI_INT,
                0,
                comm);
    self.n_owned = local_n;
  }

  void
  DirectFactorization::Implementation::scatter_solution(
    Epetra_MultiVector &x) const
  {
    const int           rank = Utilities::MPI::this_mpi_process(comm);
    const int           size = Utilities::MPI::n_mpi_processes(comm);
    std::vector<double> gathered(rank == 0 ? vector_offsets[size] : 0);
    if (rank == 0)
      for (std::size_t k = 0; k < gathered.size(); ++k)
        gathered[k] = host_vector[vector_indices[k]];
    MPI_Scatterv(gathered.data(),
                 vector_counts.data(),
                 vector_offsets.data(),
                 MPI_DOUBLE,
                 x[0],
                 x.Map().NumMyElements(),
                 MPI_DOUBLE,
                 0,
                 comm);
  }

  void
  DirectFactorization::Implementation::solve_mumps(
    Epetra_MultiVector       &x,
    const Epetra_MultiVector &b) const
  {
    const int rank    = Utilities::MPI::this_mpi_process(comm);
    const int size    = Utilities::MPI::n_mpi_processes(comm);
    const int local_n = b.Map().NumMyElements();
    setup_vector_maps(b.Map());
    std::vector<double> gathered(rank == 0 ? vector_offsets[size] : 0);
    MPI_Gatherv(b[0],
                local_n,
                MPI_DOUBLE,
                gathered.data(),
                vector_counts.data(),
                vector_offsets.data(),
                MPI_DOUBLE,
                0,
                comm);
    if (rank == 0)
    {
      host_vector.assign(n, 0.);
      for (std::size_t k = 0; k < gathered.size(); ++k)
        host_vector[vector_indices[k]] = gathered[k];
      mumps.rhs  = host_vector.data();
      mumps.nrhs = 1;
      mumps.lrhs = n;
    }
    if (on_mumps)
    {
      mumps.job = job_solve;
      dmumps_c(&mumps);
    }
    check("solve");
    scatter_solution(x);
  }

  void
  DirectFactorization::Implementation::solve_mumps_sparse(
    Epetra_MultiVector              &x,
    const std::vector<unsigned int> &indices,
    const std::vector<double>       &values) const
  {
    const int rank = Utilities::MPI::this_mpi_process(comm);
    setup_vector_maps(x.Map());
    // The sparse right-hand side on the host (ICNTL(20) = 1), the dense
    // solution there (ICNTL(21) = 0).
    std::vector<int>    ptr{1, static_cast<int>(indices.size()) + 1};
    std::vector<int>    irhs(indices.size());
    std::vector<double> rhs(values);
    for (std::size_t k = 0; k < indices.size(); ++k)
      irhs[k] = indices[k] + 1;
    if (rank == 0)
      host_vector.assign(n, 0.);
    if (on_mumps)
    {
      const bool host = rank == 0;
      mumps.nz_rhs    = indices.size();
      mumps.nrhs      = 1;
      mumps.lrhs      = n;
      mumps.rhs       = host ? host_vector.data() : nullptr;
      if (!indices.empty())
        sparse_solve(mumps, 20, host, ptr.data(), irhs.data(), rhs.data());
    }
    check("sparse solve");
    scatter_solution(x);
  }

  std::vector<double>
  DirectFactorization::Implementation::inverse_entries(
    const std::vector<unsigned int> &rows,
    const std::vector<unsigned int> &columns) const
  {
    const int           rank = Utilities::MPI::this_mpi_process(comm);
    const std::size_t   nr = rows.size(), nc = columns.size();
    std::vector<double> G(nr * nc, 0.);
    if (nr == 0 || nc == 0)
      return G;
    if (on_mumps)
    {
      // The requested entries as a sparse right-hand side in compressed
      // columns (ICNTL(30) = 1): column j asks for the rows of `rows`.
      std::vector<int> ptr, irhs;
      if (rank == 0)
      {
        ptr.assign(n + 1, 0);
        irhs.reserve(nr * nc);
        std::size_t next = 0;
        for (int j = 0; j < n; ++j)
        {
          ptr[j] = irhs.size() + 1;
          if (next < nc && columns[next] == static_cast<unsigned int>(j))
          {
            for (const auto r : rows)
              irhs.push_back(r + 1);
            ++next;
          }
        }
        ptr[n] = irhs.size() + 1;
      }
      mumps.nz_rhs = nr * nc;
      mumps.nrhs   = n;
      mumps.lrhs   = n;
      sparse_solve(mumps, 30, rank == 0, ptr.data(), irhs.data(), G.data());
    }
    check("inverse-entries");
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      MPI_Bcast(G.data(), G.size(), MPI_DOUBLE, 0, comm);
    return G;
  }

  DirectFactorization::DirectFactorization()
      : impl(std::make_unique<Implementation>())
  {
  }

  DirectFactorization::~DirectFactorization() = default;

  void
  DirectFactorization::initialize(const TrilinosWrappers::SparseMatrix &A,
                                  const std::string                    &package,
                                  const bool                            serial)
  {
    impl->comm                     = A.get_mpi_communicator();
    const Epetra_CrsMatrix &matrix = A.trilinos_matrix();
    if (package == "Amesos_Mumps")
    {
      impl->amesos.reset();
      impl->problem.reset();
      impl->use_mumps = true;
      impl->factorize_mumps(matrix, serial, false);
      return;
    }
    // The other Amesos packages of `Fluid solver/Direct solver package'.
    impl->end_mumps();
    impl->use_mumps = false;
    impl->amesos.reset(); // refers to the problem
    impl->problem = std::make_unique<Epetra_LinearProblem>();
    impl->problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&matrix));
    Amesos factory;
    impl->amesos.reset(factory.Create(package.c_str(), *impl->problem));
    AssertThrow(impl->amesos,
                ExcMessage("the Amesos package " + package
                           + " of `Fluid solver/Direct solver package' is "
                             "not available in this Trilinos"));
    AssertThrow(impl->amesos->SymbolicFactorization() == 0,
                ExcMessage(package + ": symbolic factorisation failed"));
    AssertThrow(impl->amesos->NumericFactorization() == 0,
                ExcMessage(package + ": numeric factorisation failed"));
  }

  void
  DirectFactorization::use_ordering_of(const DirectFactorization &other)
  {
    impl->given_ordering = other.impl->ordering;
  }

  void
  DirectFactorization::initialize_transpose(
    const TrilinosWrappers::SparseMatrix &A,
    const bool                            serial)
  {
    impl->comm = A.get_mpi_communicator();
    impl->amesos.reset();
    impl->problem.reset();
    impl->use_mumps = true;
    impl->factorize_mumps(A.trilinos_matrix(), serial, true);
  }

  void
  DirectFactorization::solve_sparse(TrilinosWrappers::MPI::Vector   &x,
                                    const std::vector<unsigned int> &indices,
                                    const std::vector<double> &values) const
  {
    Assert(initialized(), ExcMessage("solve() before initialize()"));
    if (!impl->use_mumps)
    {
      // Another package: a dense right-hand side.
      TrilinosWrappers::MPI::Vector b(x);
      b = 0;
      for (std::size_t k = 0; k < indices.size(); ++k)
        if (b.in_local_range(indices[k]))
          b(indices[k]) = values[k];
      b.compress(VectorOperation::insert);
      solve(x, b);
      return;
    }
    impl->solve_mumps_sparse(x.trilinos_vector(), indices, values);
  }

  std::vector<double>
  DirectFactorization::inverse_entries(
    const std::vector<unsigned int> &rows,
    const std::vector<unsigned int> &columns) const
  {
    AssertThrow(impl->use_mumps,
                ExcMessage("inverse entries need the MUMPS factorisation"));
    return impl->inverse_entries(rows, columns);
  }

  void
  DirectFactorization::solve(TrilinosWrappers::MPI::Vector       &x,
                             const TrilinosWrappers::MPI::Vector &b) const
  {
    Assert(initialized(), ExcMessage("solve() before initialize()"));
    if (impl->use_mumps)
    {
      impl->solve_mumps(x.trilinos_vector(), b.trilinos_vector());
      return;
    }
    impl->problem->SetLHS(&x.trilinos_vector());
    impl->problem->SetRHS(const_cast<Epetra_MultiVector *>(
      static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
    AssertThrow(impl->amesos->Solve() == 0,
                ExcMessage("direct solver: the solve failed"));
  }

  bool
  DirectFactorization::initialized() const
  {
    return impl->use_mumps ? impl->analysed : impl->amesos != nullptr;
  }

  void
  DirectFactorization::release()
  {
    impl->end_mumps();
    impl->amesos.reset();
    impl->problem.reset();
    impl->use_mumps = false;
  }
} // namespace permeate
