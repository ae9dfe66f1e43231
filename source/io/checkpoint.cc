// Checkpoint directories; see include/permeate/io/checkpoint.h.
#include <permeate/io/checkpoint.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace permeate
{
  namespace fs = std::filesystem;

  namespace
  {
    const std::string magic  = "permeate checkpoint, format 1\n";
    const std::string prefix = "checkpoint-";

    std::string
    name_of(const unsigned int step)
    {
      std::string n = std::to_string(step);
      return prefix + std::string(n.size() < 8 ? 8 - n.size() : 0, '0') + n;
    }

    /// The step of a complete checkpoint's directory name, or -1.
    long
    step_of(const std::string &name)
    {
      if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size())
        return -1;
      const std::string digits = name.substr(prefix.size());
      if (!std::all_of(digits.begin(),
                       digits.end(),
                       [](const char c) { return c >= '0' && c <= '9'; }))
        return -1;
      return std::stol(digits);
    }

    std::vector<std::pair<long, fs::path>>
    complete_checkpoints(const std::string &directory)
    {
      std::vector<std::pair<long, fs::path>> found;
      if (!fs::is_directory(directory))
        return found;
      for (const auto &e : fs::directory_iterator(directory))
        if (e.is_directory())
        {
          const long s = step_of(e.path().filename().string());
          if (s >= 0 && fs::exists(e.path() / "state.bin"))
            found.emplace_back(s, e.path());
        }
      std::sort(found.begin(), found.end());
      return found;
    }
  } // namespace

  CheckpointStore::CheckpointStore(const std::string &output_directory,
                                   MPI_Comm           comm)
      : directory(output_directory)
      , comm(comm)
  {
  }

  std::string
  CheckpointStore::begin(const unsigned int step) const
  {
    const std::string partial = directory + "/" + name_of(step) + ".partial";
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      fs::remove_all(partial);
      fs::create_directories(partial);
    }
    MPI_Barrier(comm);
    return partial;
  }

  void
  CheckpointStore::commit(const unsigned int step,
                          const BinaryOut   &state,
                          const std::string &fingerprint) const
  {
    // Every rank has finished its part of the mesh file.
    MPI_Barrier(comm);
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      const std::string partial = directory + "/" + name_of(step) + ".partial";
      {
        std::ofstream out(partial + "/state.bin", std::ios::binary);
        BinaryOut     header;
        header.put(fingerprint);
        header.put(step);
        header.put(state.bytes());
        header.put(fnv1a(state.bytes().data(), state.bytes().size()));
        out << magic << header.bytes();
        out.close();
        if (!out)
          throw std::runtime_error("cannot write the checkpoint " + partial
                                   + "/state.bin");
      }
      const fs::path final_path = fs::path(directory) / name_of(step);
      fs::remove_all(final_path);
      fs::rename(partial, final_path);
      // Keep the newest two. A checkpoint is first renamed out of the
      // names a resumption or a user looks for (checkpoint-<step>), then
      // removed: a run killed while removing it leaves a `.removing'
      // directory, cleared by the next commit, never a half-emptied
      // checkpoint-<step> beside the complete ones.
      auto all = complete_checkpoints(directory);
      for (std::size_t i = 0; i + 2 < all.size(); ++i)
      {
        const fs::path doomed = all[i].second.string() + ".removing";
        fs::remove_all(doomed);
        fs::rename(all[i].second, doomed);
      }
      std::vector<fs::path> leftovers;
      for (const auto &e : fs::directory_iterator(directory))
        if (e.is_directory()
            && e.path().filename().string().rfind(prefix, 0) == 0
            && e.path().extension() == ".removing")
          leftovers.push_back(e.path());
      for (const auto &p : leftovers)
        fs::remove_all(p);
    }
    MPI_Barrier(comm);
  }

  std::optional<CheckpointStore::Checkpoint>
  CheckpointStore::newest() const
  {
    // Rank 0 looks, every rank learns the same answer.
    long        step = -1;
    std::string path;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      const auto all = complete_checkpoints(directory);
      if (!all.empty())
      {
        step = all.back().first;
        path = all.back().second.string();
      }
    }
    step = dealii::Utilities::MPI::broadcast(comm, step, 0);
    path = dealii::Utilities::MPI::broadcast(comm, path, 0);
    if (step < 0)
      return std::nullopt;
    return Checkpoint{path, static_cast<unsigned int>(step)};
  }

  BinaryIn
  CheckpointStore::read_state(const Checkpoint  &checkpoint,
                              const std::string &fingerprint) const
  {
    const std::string file = checkpoint.directory + "/state.bin";
    std::ifstream     in(file, std::ios::binary);
    std::string       bytes((std::istreambuf_iterator<char>(in)),
                      std::istreambuf_iterator<char>());
    if (bytes.compare(0, magic.size(), magic) != 0)
      throw std::runtime_error(file + " is not a permeate checkpoint");
    BinaryIn      header(bytes.substr(magic.size()), file);
    std::string   stored_fingerprint, state;
    unsigned int  step     = 0;
    std::uint64_t checksum = 0;
    header.get(stored_fingerprint);
    header.get(step);
    header.get(state);
    header.get(checksum);
    if (checksum != fnv1a(state.data(), state.size()) || !header.at_end()
        || step != checkpoint.step)
      throw std::runtime_error(file + " is damaged (checksum)");
    if (stored_fingerprint != fingerprint)
      throw std::runtime_error(
        "the checkpoint " + checkpoint.directory
        + " was written for a different scene: only `Simulation control/"
          "Resume', `Checkpoint interval', `Progress' and `Time stepping/End "
          "time' may change between a run and its resumption");
    return BinaryIn(state, file);
  }

  void
  remove_checkpoints(const std::string &output_directory)
  {
    if (!fs::is_directory(output_directory))
      return;
    std::vector<fs::path> old;
    for (const auto &e : fs::directory_iterator(output_directory))
    {
      const std::string n = e.path().filename().string();
      if (e.is_directory() && n.rfind(prefix, 0) == 0)
        old.push_back(e.path());
    }
    for (const auto &p : old)
      fs::remove_all(p);
  }
} // namespace permeate
