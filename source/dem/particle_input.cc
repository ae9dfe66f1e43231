// Particles from a CSV file and from a parameter string (see
// particle_system.h).
#include <permeate/core/text.h>
#include <permeate/dem/particle_system.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      std::vector<std::string>
      split(const std::string &s, const char sep)
      {
        std::vector<std::string> out;
        std::string              item;
        std::istringstream       in(s);
        while (std::getline(in, item, sep))
          out.push_back(trim(item));
        return out;
      }

      template <int dim>
      Particle<dim>
      default_particle(const MaterialParameters &m)
      {
        Particle<dim> p;
        p.radius  = 0.5 * m.particle_diameter;
        p.density = m.particle_density;
        return p;
      }
    } // namespace

    template <int dim>
    std::vector<Particle<dim>>
    read_particles_csv(const std::string        &filename,
                       const MaterialParameters &material)
    {
      std::ifstream in(filename);
      if (!in)
        throw std::runtime_error("Cannot open particle file '" + filename
                                 + "'.");
      std::string line;
      std::getline(in, line);
      const std::vector<std::string>               header = split(line, ',');
      std::unordered_map<std::string, std::size_t> column;
      for (std::size_t c = 0; c < header.size(); ++c)
        column[header[c]] = c;
      const char *axes = "xyz";
      for (int k = 0; k < dim; ++k)
        if (column.count(std::string(1, axes[k])) == 0)
          throw std::runtime_error("Particle file '" + filename
                                   + "' lacks the column '"
                                   + std::string(1, axes[k]) + "'.");
      std::vector<Particle<dim>> particles;
      std::size_t                line_number = 1;
      while (std::getline(in, line))
      {
        ++line_number;
        if (trim(line).empty() || trim(line)[0] == '#')
          continue;
        const std::vector<std::string> f = split(line, ',');
        auto get = [&](const std::string &name, double &value)
        {
          const auto it = column.find(name);
          if (it == column.end() || it->second >= f.size()
              || f[it->second].empty())
            return;
          try
          {
            value = std::stod(f[it->second]);
          }
          catch (const std::exception &)
          {
            throw std::runtime_error("Particle file '" + filename + "', line "
                                     + std::to_string(line_number)
                                     + ": bad value '" + f[it->second]
                                     + "' in column '" + name + "'.");
          }
        };
        Particle<dim> p  = default_particle<dim>(material);
        double        id = 0;
        get("id", id);
        p.id = static_cast<ParticleId>(id);
        for (int k = 0; k < dim; ++k)
        {
          get(std::string(1, axes[k]), p.position(k));
          get(std::string("v") + axes[k], p.velocity(k));
        }
        if constexpr (dim == 2)
          get("omega", p.angular_velocity(0));
        else
          for (int k = 0; k < 3; ++k)
            get(std::string("w") + axes[k], p.angular_velocity(k));
        get("radius", p.radius);
        get("density", p.density);
        const auto m = column.find("motion");
        if (m != column.end() && m->second < f.size())
        {
          const std::string &type = f[m->second];
          if (type == "fixed")
            p.motion = MotionType::fixed;
          else if (type == "prescribed")
            p.motion = MotionType::prescribed;
          else if (type.empty() || type == "free")
            p.motion = MotionType::free;
          else
            throw std::runtime_error(
              "Particle file '" + filename + "', line "
              + std::to_string(line_number) + ": motion '" + type
              + "' is not one of free, fixed, prescribed.");
        }
        p.set_mass_from_density();
        particles.push_back(p);
      }
      return particles;
    }

    template <int dim>
    std::vector<Particle<dim>>
    parse_particle_list(const std::string        &list,
                        const MaterialParameters &material)
    {
      std::vector<Particle<dim>> particles;
      for (const std::string &entry : split(list, ';'))
      {
        if (entry.empty())
          continue;
        std::vector<double> v;
        for (const std::string &number : split(entry, ','))
          v.push_back(std::stod(number));
        if (v.size() != static_cast<std::size_t>(dim)
            && v.size() != static_cast<std::size_t>(2 * dim))
          throw std::invalid_argument(
            "DEM particle list entry '" + entry + "' must have "
            + std::to_string(dim) + " (position) or " + std::to_string(2 * dim)
            + " (position, velocity) numbers.");
        Particle<dim> p = default_particle<dim>(material);
        for (int k = 0; k < dim; ++k)
        {
          p.position(k) = v[k];
          if (v.size() == static_cast<std::size_t>(2 * dim))
            p.velocity(k) = v[dim + k];
        }
        p.set_mass_from_density();
        particles.push_back(p);
      }
      return particles;
    }

#define PERMEATE_DEM_INSTANTIATE(dim)                           \
  template std::vector<Particle<dim>> read_particles_csv<dim>(  \
    const std::string &, const MaterialParameters &);           \
  template std::vector<Particle<dim>> parse_particle_list<dim>( \
    const std::string &, const MaterialParameters &);

    PERMEATE_DEM_INSTANTIATE(2)
    PERMEATE_DEM_INSTANTIATE(3)
#undef PERMEATE_DEM_INSTANTIATE
  } // namespace dem
} // namespace permeate
