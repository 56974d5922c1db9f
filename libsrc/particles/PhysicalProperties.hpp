// mSPH: constant/physicalProperties.
//
//   rho0             1000;             // reference density [kg/m^3]
//   g                (0 -9.81);        // gravity [m/s^2], as many components as the case has dimensions
//   equationOfState
//   {
//       type         tait;             // paper Eq. 6, gamma 7
//       c0           24;               // [m/s], or instead:
//       // coefSound 16;  Umax 1.5;    // c0 = coefSound * Umax
//   }
#pragma once

#include "core/Dictionary.hpp"
#include "particles/TaitEquation.hpp"
#include "particles/Vector.hpp"

namespace msph {

template <int dim>
struct PhysicalProperties {
    double rho0 = 1000;
    Vector<dim> g = Vector<dim>::Zero();
    TaitEquation eos;

    explicit PhysicalProperties(const Dictionary& dict);
};

extern template struct PhysicalProperties<2>;
extern template struct PhysicalProperties<3>;

}  // namespace msph
