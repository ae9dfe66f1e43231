// The scratch data of the flow solver's cell and face terms: FEValues of
// the cell and its faces, the solution's values there, and the primitive
// Taylor-Hood shape functions' components.
#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>

#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    template <int dim>
    struct CellScratch
    {
      CellScratch(const dealii::Mapping<dim>  &mapping,
                  const dealii::FESystem<dim> &fe)
          : fe_values(mapping,
                      fe,
                      dealii::QGauss<dim>(fe.degree + 2),
                      dealii::update_values | dealii::update_gradients
                        | dealii::update_quadrature_points
                        | dealii::update_JxW_values)
          , fe_face_values(mapping,
                           fe,
                           dealii::QGauss<dim - 1>(fe.degree + 2),
                           dealii::update_values | dealii::update_gradients
                             | dealii::update_quadrature_points
                             | dealii::update_normal_vectors
                             | dealii::update_JxW_values)
      {
        const unsigned int nd = fe.n_dofs_per_cell();
        resize(fe_values.n_quadrature_points);
        face_grad_u.resize(fe_face_values.n_quadrature_points);
        phi.resize(nd);
        grad_phi.resize(nd);
        component.resize(nd);
        for (unsigned int i = 0; i < nd; ++i)
          component[i] = fe.system_to_component_index(i).first;
      }
      /// Size the per-point arrays for a quadrature of @p nq points (cut
      /// cells have their own).
      void
      resize(const unsigned int nq)
      {
        if (u.size() == nq)
          return;
        u.resize(nq);
        u_old.resize(nq);
        u_older.resize(nq);
        grad_u.resize(nq);
        grad_u_old.resize(nq);
        grad_u_older.resize(nq);
        div_u.resize(nq);
        p.resize(nq);
      }
      CellScratch(const CellScratch &) = delete;

      dealii::FEValues<dim>               fe_values;
      dealii::FEFaceValues<dim>           fe_face_values;
      std::vector<dealii::Tensor<1, dim>> u, u_old, u_older;
      std::vector<dealii::Tensor<2, dim>> grad_u, grad_u_old, grad_u_older;
      std::vector<double>                 div_u, p;
      std::vector<dealii::Tensor<2, dim>> face_grad_u;
      /// The cell's DoF values of the solution and its two older levels.
      std::vector<double> dof_values, old_dof_values, older_dof_values;
      std::vector<double> phi;
      std::vector<dealii::Tensor<1, dim>> grad_phi;
      std::vector<unsigned int>           component;
    };
  } // namespace fluid_internal
} // namespace permeate
