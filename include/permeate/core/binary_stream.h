// Binary streams for checkpoints: the exact bytes of numbers (so that a
// resumed run continues from bit-identical state), with a size check on
// reading. A ground-floor header: it includes nothing of the project, so
// every concern (DEM, coupling, fluid, output) can serialise its own state.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace permeate
{
  /// Appends values to a byte buffer. Arithmetic types, enums and arrays of
  /// them are stored as their bytes (checkpoints are read back on the same
  /// kind of machine); strings and vectors with their length first, pairs as
  /// their two members.
  class BinaryOut
  {
  public:
    template <typename T>
    void
    put(const T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>,
                    "BinaryOut::put: a type with its own layout needs its "
                    "own writer");
      buffer.append(reinterpret_cast<const char *>(&value), sizeof(T));
    }

    void
    put(const std::string &s)
    {
      put<std::uint64_t>(s.size());
      buffer.append(s);
    }

    template <typename A, typename B>
    void
    put(const std::pair<A, B> &p)
    {
      put(p.first);
      put(p.second);
    }

    template <typename T>
    void
    put(const std::vector<T> &v)
    {
      put<std::uint64_t>(v.size());
      for (const auto &x : v)
        put(x);
    }

    /// Fixed-size dense storage (e.g. an Eigen vector): @p n doubles.
    void
    put_doubles(const double *data, const std::size_t n)
    {
      buffer.append(reinterpret_cast<const char *>(data), n * sizeof(double));
    }

    const std::string &
    bytes() const
    {
      return buffer;
    }

  private:
    std::string buffer;
  };

  /// Reads what a BinaryOut wrote, in the same order. A read past the end
  /// (a truncated or foreign file) throws with @p source in the message.
  class BinaryIn
  {
  public:
    BinaryIn(std::string bytes, std::string source)
        : buffer(std::move(bytes))
        , source(std::move(source))
    {
    }

    template <typename T>
    void
    get(T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      take(reinterpret_cast<char *>(&value), sizeof(T));
    }

    void
    get(std::string &s)
    {
      std::uint64_t n = 0;
      get(n);
      check(n);
      s.assign(buffer, position, n);
      position += n;
    }

    template <typename A, typename B>
    void
    get(std::pair<A, B> &p)
    {
      get(p.first);
      get(p.second);
    }

    template <typename T>
    void
    get(std::vector<T> &v)
    {
      std::uint64_t n = 0;
      get(n);
      // Each element takes at least one byte: a corrupt length cannot make
      // us allocate more than the file holds.
      check(n);
      v.resize(n);
      for (auto &x : v)
        get(x);
    }

    template <typename T>
    T
    get()
    {
      T value{};
      get(value);
      return value;
    }

    void
    get_doubles(double *data, const std::size_t n)
    {
      take(reinterpret_cast<char *>(data), n * sizeof(double));
    }

    bool
    at_end() const
    {
      return position == buffer.size();
    }

  private:
    void
    check(const std::size_t n) const
    {
      if (n > buffer.size() - position)
        throw std::runtime_error("the checkpoint file " + source
                                 + " is truncated or not a permeate "
                                   "checkpoint");
    }

    void
    take(char *data, const std::size_t n)
    {
      check(n);
      std::memcpy(data, buffer.data() + position, n);
      position += n;
    }

    std::string buffer;
    std::string source;
    std::size_t position = 0;
  };

  /// 64-bit FNV-1a hash of bytes: the fingerprint of a scene and the
  /// checksum of a state (not cryptographic).
  inline std::uint64_t
  fnv1a(const void   *data,
        std::size_t   n,
        std::uint64_t hash = 14695981039346656037ull)
  {
    const auto *p = static_cast<const unsigned char *>(data);
    for (std::size_t i = 0; i < n; ++i)
    {
      hash ^= p[i];
      hash *= 1099511628211ull;
    }
    return hash;
  }
} // namespace permeate
