#include "fem/model_factory.h"

#include "fem/models/linear_elastic.h"
#include "fem/models/von_mises.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace femxdem::fem
{
  std::string
  material_subsection(const unsigned int id)
  {
    return "Material " + std::to_string(id);
  }

  void
  ModelRegistry::add(const std::string &name, Declare declare, Create create)
  {
    AssertThrow(entries.count(name) == 0,
                ExcMessage("material model '" + name +
                           "' is registered twice"));
    entries.emplace(name, Entry{std::move(declare), std::move(create)});
  }

  std::string
  ModelRegistry::names() const
  {
    std::string s;
    for (const auto &e : entries)
      s += (s.empty() ? "" : "|") + e.first;
    return s;
  }

  bool
  ModelRegistry::has(const std::string &name) const
  {
    return entries.count(name) != 0;
  }

  void
  ModelRegistry::declare_parameters(ParameterHandler &prm) const
  {
    for (unsigned int id = 0; id < n_material_ids; ++id)
      {
        prm.enter_subsection(material_subsection(id));
        prm.declare_entry(
          "Model",
          "linear elastic",
          Patterns::Selection(names()),
          "Constitutive model of the cells with this material id");
        prm.declare_entry(
          "Maximum strain increment",
          "0",
          Patterns::Double(0),
          "If positive: an evaluation whose strain increment from the committed "
          "state exceeds this (max. abs. component) reports failure, which cuts "
          "the load step. 0: no limit");
        for (const auto &e : entries)
          {
            prm.enter_subsection(e.first);
            e.second.declare(prm);
            prm.leave_subsection();
          }
        prm.leave_subsection();
      }
  }

  namespace
  {
    /** Decorator: refuses trial strain increments above a limit. */
    class GuardedPoint : public MaterialPoint
    {
    public:
      GuardedPoint(std::unique_ptr<MaterialPoint> inner, const double limit)
        : inner(std::move(inner))
        , limit(limit)
      {}

      MaterialResponse
      evaluate(const Tensor<2, 3> &grad_u, const double dt) override
      {
        const SymmetricTensor<2, 3> increment =
          symmetrize(grad_u - committed_grad_u);
        double largest = 0;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = i; j < 3; ++j)
            largest = std::max(largest, std::abs(increment[i][j]));
        if (largest > limit)
          {
            MaterialResponse r;
            r.converged = false;
            std::ostringstream m;
            m << "strain increment " << largest
              << " exceeds Maximum strain increment = " << limit;
            r.message = m.str();
            return r;
          }
        trial_grad_u = grad_u;
        return inner->evaluate(grad_u, dt);
      }

      void
      commit() override
      {
        committed_grad_u = trial_grad_u;
        inner->commit();
      }

      void
      get_state_variables(std::vector<double> &values) const override
      {
        inner->get_state_variables(values);
      }

      void
      save(std::vector<char> &bytes) const override
      {
        inner->save(bytes);
        const char *p = reinterpret_cast<const char *>(&committed_grad_u);
        bytes.insert(bytes.end(), p, p + sizeof(committed_grad_u));
      }

      void
      load(const std::vector<char> &bytes) override
      {
        AssertThrow(bytes.size() >= sizeof(committed_grad_u),
                    ExcMessage(
                      "guarded material point: checkpoint record too short"));
        const std::size_t n = bytes.size() - sizeof(committed_grad_u);
        std::memcpy(&committed_grad_u,
                    bytes.data() + n,
                    sizeof(committed_grad_u));
        trial_grad_u = committed_grad_u;
        inner->load(std::vector<char>(bytes.begin(), bytes.begin() + n));
      }

    private:
      std::unique_ptr<MaterialPoint> inner;
      const double                   limit;
      Tensor<2, 3>                   committed_grad_u, trial_grad_u;
    };

    class GuardedModel : public ConstitutiveModel
    {
    public:
      GuardedModel(std::unique_ptr<ConstitutiveModel> inner, const double limit)
        : inner(std::move(inner))
        , limit(limit)
      {}

      std::unique_ptr<MaterialPoint>
      create_material_point(const PointInfo &info) const override
      {
        return std::make_unique<GuardedPoint>(inner->create_material_point(
                                                info),
                                              limit);
      }

      std::vector<std::string>
      state_variable_names() const override
      {
        return inner->state_variable_names();
      }

      std::vector<std::string>
      state_variable_units() const override
      {
        return inner->state_variable_units();
      }

      double
      cost_per_point() const override
      {
        return inner->cost_per_point();
      }

    private:
      std::unique_ptr<ConstitutiveModel> inner;
      const double                       limit;
    };
  } // namespace

  std::unique_ptr<ConstitutiveModel>
  ModelRegistry::create(ParameterHandler   &prm,
                        const unsigned int  material_id,
                        const ModelContext &context) const
  {
    AssertThrow(material_id < n_material_ids,
                ExcMessage("material id " + std::to_string(material_id) +
                           " has no parameter subsection: ids 0.." +
                           std::to_string(n_material_ids - 1) +
                           " are supported"));
    prm.enter_subsection(material_subsection(material_id));
    const std::string name  = prm.get("Model");
    const double      limit = prm.get_double("Maximum strain increment");
    prm.enter_subsection(name);
    std::unique_ptr<ConstitutiveModel> model;
    try
      {
        model = entries.at(name).create(prm, context);
      }
    catch (...)
      {
        prm.leave_subsection();
        prm.leave_subsection();
        throw;
      }
    prm.leave_subsection();
    prm.leave_subsection();
    if (limit > 0)
      return std::make_unique<GuardedModel>(std::move(model), limit);
    return model;
  }

  void
  register_builtin_models(ModelRegistry &registry)
  {
    registry.add(
      "linear elastic",
      [](ParameterHandler &prm) { ElasticParameters::declare_parameters(prm); },
      [](ParameterHandler &prm,
         const ModelContext &) -> std::unique_ptr<ConstitutiveModel> {
        ElasticParameters p;
        p.parse_parameters(prm);
        return std::make_unique<LinearElasticModel>(p);
      });
    registry.add(
      "von Mises",
      [](ParameterHandler &prm) {
        VonMisesParameters::declare_parameters(prm);
      },
      [](ParameterHandler &prm,
         const ModelContext &) -> std::unique_ptr<ConstitutiveModel> {
        VonMisesParameters p;
        p.parse_parameters(prm);
        return std::make_unique<VonMisesModel>(p);
      });
  }
} // namespace femxdem::fem
