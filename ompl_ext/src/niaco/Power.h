#ifndef TERRAPLAN_OMPL_EXT_SRC_NIACO_POWER_H
#define TERRAPLAN_OMPL_EXT_SRC_NIACO_POWER_H

// x^e for NIACO's exponents alpha and beta, evaluated for every candidate step of every ant.

#include <cmath>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            namespace niaco
            {
                /** x^e with fast paths for the common integer exponents. */
                struct Power
                {
                    double e;
                    int ie;  // e when it is a small non-negative integer, else -1
                    explicit Power(double exponent) : e(exponent)
                    {
                        ie = (exponent >= 0.0 && exponent <= 16.0 && exponent == std::floor(exponent)) ? int(exponent)
                                                                                                       : -1;
                    }
                    double operator()(double x) const
                    {
                        if (ie < 0)
                            return std::pow(x, e);
                        double r = 1.0, b = x;
                        for (int k = ie; k > 0; k >>= 1, b *= b)
                            if (k & 1)
                                r *= b;
                        return r;
                    }
                };
            }  // namespace niaco
        }      // namespace detail
    }          // namespace ompl_ext
}  // namespace terraplan

#endif
