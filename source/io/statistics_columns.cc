#include <plyfrac/io/statistics_columns.h>

namespace plyfrac
{
  namespace io
  {
    namespace
    {
      template <int dim>
      using Report = solver::StepReport<dim>;

      /**
       * An entry of the table: the columns it adds for a run whose first
       * report is the argument (one column, or a group that depends on the
       * run).
       */
      template <int dim>
      using StatisticsEntry =
        std::function<std::vector<StatisticsColumn<dim>>(const Report<dim> &)>;

      /// An entry of one column.
      template <int dim, typename Getter>
      StatisticsEntry<dim>
      column(const std::string &header, const std::string &unit, Getter get)
      {
        return [=](const Report<dim> &) {
          return std::vector<StatisticsColumn<dim>>{
            {header, unit, [get](const Report<dim> &r) -> StatisticsValue {
               return get(r);
             }}};
        };
      }

      /// A count (written as an integer).
      StatisticsValue
      count(const std::uint64_t n)
      {
        return n;
      }

      const char axes[] = "xyz";

      /// name_<axis>_unit for the dim components of a vector.
      std::string
      component(const std::string &name,
                const unsigned int d,
                const std::string &unit)
      {
        return name + "_" + axes[d] + "_" + unit;
      }

      /// The columns of a vector per boundary id of @p ids (e.g. the
      /// reactions): <prefix>_<id>_<axis>_N, empty where the row's map has
      /// no such id.
      template <int dim, typename Map>
      std::vector<StatisticsColumn<dim>>
      force_columns(const std::string &prefix,
                    const Map         &ids,
                    Map Report<dim>::*member,
                    bool Report<dim>::*available)
      {
        std::vector<StatisticsColumn<dim>> columns;
        for (const auto &entry : ids)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const auto id = entry.first;
              columns.push_back(
                {prefix + "_" + std::to_string(int(id)) + "_" + axes[d] + "_N",
                 "N",
                 [=](const Report<dim> &r) -> StatisticsValue {
                   if (available != nullptr && !(r.*available))
                     return {};
                   const auto found = (r.*member).find(id);
                   if (found == (r.*member).end())
                     return {};
                   return found->second[d];
                 }});
            }
        return columns;
      }

      /**
       * The columns of a list of @p n vectors of the report (@p member,
       * e.g. the probes' displacements), named by @p name (item, axis);
       * empty where a row's list is shorter (an increment's row).
       */
      template <int dim, typename Name>
      std::vector<StatisticsColumn<dim>>
      vector_list_columns(
        const std::size_t                   n,
        const Name                         &name,
        const std::string                  &unit,
        std::vector<dealii::Tensor<1, dim>> Report<dim>::*member)
      {
        std::vector<StatisticsColumn<dim>> columns;
        for (unsigned int k = 0; k < n; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            columns.push_back(
              {name(k, d), unit, [=](const Report<dim> &r) -> StatisticsValue {
                 if (k >= (r.*member).size())
                   return {};
                 return (r.*member)[k][d];
               }});
        return columns;
      }



      /**
       * The columns of statistics.csv, in order. Each entry gives one
       * column or a group of columns generated from the run's first report.
       */
      template <int dim>
      const std::vector<StatisticsEntry<dim>> &
      table()
      {
        using R = Report<dim>;
        using C = std::vector<StatisticsColumn<dim>>;
        static const std::vector<StatisticsEntry<dim>> entries = {
          column<dim>("step", "", [](const R &r) { return count(r.step); }),
          column<dim>("increment",
                      "",
                      [](const R &r) { return count(r.increment); }),
          column<dim>("time_s", "s", [](const R &r) { return r.time; }),
          column<dim>("time_step_s",
                      "s",
                      [](const R &r) { return r.time_step; }),
          column<dim>("kinetic_energy_mJ",
                      "mJ",
                      [](const R &r) { return r.kinetic_energy; }),
          column<dim>("internal_energy_mJ",
                      "mJ",
                      [](const R &r) { return r.internal_energy; }),
          column<dim>("external_work_mJ",
                      "mJ",
                      [](const R &r) { return r.external_work; }),
          column<dim>("damping_work_mJ",
                      "mJ",
                      [](const R &r) { return r.damping_work; }),
          column<dim>("energy_error_mJ",
                      "mJ",
                      [](const R &r) { return r.energy_error(); }),
          column<dim>("dissipated_energy_mJ",
                      "mJ",
                      [](const R &r) { return r.dissipated_energy; }),
          column<dim>("plastic_points",
                      "",
                      [](const R &r) { return count(r.plastic_points); }),
          column<dim>("delaminated_area_mm2",
                      "mm^2",
                      [](const R &r) { return r.delaminated_area; }),
          column<dim>("damaged_area_mm2",
                      "mm^2",
                      [](const R &r) { return r.damaged_area; }),
          column<dim>("opened_crack_area_mm2",
                      "mm^2",
                      [](const R &r) { return r.opened_crack_area; }),
          // The applied load (N).
          [](const R &) {
            C columns;
            for (unsigned int d = 0; d < dim; ++d)
              columns.push_back({component("load", d, "N"),
                                 "N",
                                 [d](const R &r) -> StatisticsValue {
                                   return r.applied_load[d];
                                 }});
            return columns;
          },
          // Reactions per boundary id with prescribed displacements (N).
          [](const R &first) {
            return force_columns<dim>("reaction",
                                      first.reactions,
                                      &R::reactions,
                                      nullptr);
          },
          // Reactions at the pinned points (N).
          [](const R &first) {
            return vector_list_columns<dim>(
              first.pinned_reactions.size(),
              [](const unsigned int p, const unsigned int d) {
                return "reaction_pin" + std::to_string(p) + "_" + axes[d] +
                       "_N";
              },
              "N",
              &R::pinned_reactions);
          },
          // Probe displacements (mm).
          [](const R &first) {
            return vector_list_columns<dim>(
              first.probes.size(),
              [](const unsigned int p, const unsigned int d) {
                return "probe" + std::to_string(p) + "_u" + axes[d] + "_mm";
              },
              "mm",
              &R::probes);
          },
          // Further probe fields (Output/Probe fields).
          [](const R &first) {
            C columns;
            for (unsigned int k = 0; k < first.probe_fields.size(); ++k)
              columns.push_back({first.probe_fields[k].first,
                                 "",
                                 [k](const R &r) -> StatisticsValue {
                                   if (k >= r.probe_fields.size())
                                     return {};
                                   return r.probe_fields[k].second;
                                 }});
            return columns;
          },
          // Cracked area of each ply (softening materials; mm^2).
          [](const R &first) {
            C columns;
            for (unsigned int k = 0; k < first.cracked_area.size(); ++k)
              columns.push_back(
                {"cracked_area_ply" + std::to_string(k) + "_mm2",
                 "mm^2",
                 [k](const R &r) -> StatisticsValue {
                   if (k >= r.cracked_area.size())
                     return {};
                   return r.cracked_area[k];
                 }});
            return columns;
          },
          // Load-point control (mm).
          [](const R &first) {
            C columns;
            if (first.has_load_point)
              columns.push_back({"load_point_displacement_mm",
                                 "mm",
                                 [](const R &r) -> StatisticsValue {
                                   if (!r.has_load_point)
                                     return {};
                                   return r.load_point_displacement;
                                 }});
            return columns;
          },
          // Contact (runs with contact).
          [](const R &first) {
            C columns;
            if (!first.has_contact)
              return columns;
            const auto with_contact = [](auto get) {
              return [get](const R &r) -> StatisticsValue {
                if (!r.has_contact)
                  return {};
                return get(r);
              };
            };
            columns = {{"contact_energy_mJ", "mJ", with_contact([](const R &r) {
                          return r.contact_energy;
                        })},
                       {"friction_dissipation_mJ",
                        "mJ",
                        with_contact(
                          [](const R &r) { return r.friction_dissipation; })},
                       {"contact_searches", "", with_contact([](const R &r) {
                          return count(r.contact_searches);
                        })},
                       {"contact_pairs", "", with_contact([](const R &r) {
                          return count(r.contact_pairs);
                        })},
                       {"late_contact_pairs", "", with_contact([](const R &r) {
                          return count(r.late_contact_pairs);
                        })},
                       {"contact_points", "", with_contact([](const R &r) {
                          return count(r.contact_points);
                        })}};
            const C forces = force_columns<dim>("contact",
                                                first.contact_forces,
                                                &R::contact_forces,
                                                &R::has_contact);
            columns.insert(columns.end(), forces.begin(), forces.end());
            for (unsigned int d = 0; d < dim; ++d)
              columns.push_back({component("impactor_force", d, "N"),
                                 "N",
                                 with_contact([d](const R &r) {
                                   return r.impactor_force[d];
                                 })});
            for (unsigned int d = 0; d < dim; ++d)
              columns.push_back({component("impactor", d, "mm"),
                                 "mm",
                                 with_contact([d](const R &r) {
                                   return r.impactor_center[d];
                                 })});
            return columns;
          },
          column<dim>("newton_iterations",
                      "",
                      [](const R &r) { return count(r.newton_iterations); }),
          column<dim>("linear_iterations", "", [](const R &r) {
            return count(r.linear_iterations);
          })};
        return entries;
      }
    } // namespace



    template <int dim>
    std::vector<StatisticsColumn<dim>>
    statistics_columns(const solver::StepReport<dim> &first)
    {
      std::vector<StatisticsColumn<dim>> columns;
      for (const auto &entry : table<dim>())
        {
          const auto group = entry(first);
          columns.insert(columns.end(), group.begin(), group.end());
        }
      return columns;
    }



    template <int dim>
    void
    write_statistics_header(std::ostream                             &out,
                            const std::vector<StatisticsColumn<dim>> &columns)
    {
      for (unsigned int c = 0; c < columns.size(); ++c)
        out << (c > 0 ? "," : "") << columns[c].header;
    }



    template <int dim>
    void
    write_statistics_row(std::ostream                             &out,
                         const std::vector<StatisticsColumn<dim>> &columns,
                         const solver::StepReport<dim>            &report)
    {
      for (unsigned int c = 0; c < columns.size(); ++c)
        {
          if (c > 0)
            out << ',';
          const StatisticsValue value = columns[c].get(report);
          if (const double *x = std::get_if<double>(&value))
            out << *x;
          else if (const std::uint64_t *n = std::get_if<std::uint64_t>(&value))
            out << *n;
        }
    }



    template std::vector<StatisticsColumn<2>>
    statistics_columns(const solver::StepReport<2> &);
    template std::vector<StatisticsColumn<3>>
    statistics_columns(const solver::StepReport<3> &);
    template void
    write_statistics_header(std::ostream &,
                            const std::vector<StatisticsColumn<2>> &);
    template void
    write_statistics_header(std::ostream &,
                            const std::vector<StatisticsColumn<3>> &);
    template void
    write_statistics_row(std::ostream &,
                         const std::vector<StatisticsColumn<2>> &,
                         const solver::StepReport<2> &);
    template void
    write_statistics_row(std::ostream &,
                         const std::vector<StatisticsColumn<3>> &,
                         const solver::StepReport<3> &);
  } // namespace io
} // namespace plyfrac
