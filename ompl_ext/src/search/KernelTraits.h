#ifndef TERRAPLAN_OMPL_EXT_SRC_SEARCH_KERNEL_TRAITS_H
#define TERRAPLAN_OMPL_EXT_SRC_SEARCH_KERNEL_TRAITS_H

// Compile-time questions the lattice search asks of a kernel (objectives/LatticeView.h).

#include <terraplan/objectives/LatticeView.h>

#include <type_traits>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            /** Whether a kernel says its edges are costly to evaluate (member COSTLY_EDGES). */
            template <class Kernel, class = void>
            struct CostlyEdges : std::false_type
            {
            };
            template <class Kernel>
            struct CostlyEdges<Kernel, std::void_t<decltype(Kernel::COSTLY_EDGES)>>
                : std::integral_constant<bool, Kernel::COSTLY_EDGES>
            {
            };
            template <class Kernel>
            constexpr bool costlyEdges()
            {
                return CostlyEdges<Kernel>::value;
            }

            /** Whether a kernel's edge masks are symmetric by construction (edge a -> b iff
                b -> a): the objectives' kernels (both ends free; a grade limit on |dz| / run,
                whose sign flips exactly). Others (tests' tables, OMPL calls): not assumed. */
            template <class Kernel>
            struct SymmetricMasks : std::false_type
            {
            };
            template <class W>
            struct SymmetricMasks<objectives::LineIntegralKernelT<W>> : std::true_type
            {
            };
            template <class W>
            struct SymmetricMasks<objectives::PaperStepKernelT<W>> : std::true_type
            {
            };
            template <class W>
            struct SymmetricMasks<objectives::WeightedSlopeKernelT<W>> : std::true_type
            {
            };
            template <class Kernel>
            constexpr bool symmetricMasks()
            {
                return SymmetricMasks<Kernel>::value;
            }

            /** The lattice directions a kernel may use (member DIRECTIONS; 8 without one). */
            template <class Kernel, class = void>
            struct KernelDirections : std::integral_constant<int, 8>
            {
            };
            template <class Kernel>
            struct KernelDirections<Kernel, std::void_t<decltype(Kernel::DIRECTIONS)>>
                : std::integral_constant<int, Kernel::DIRECTIONS>
            {
            };
            template <class Kernel>
            constexpr int kernelDirections()
            {
                return KernelDirections<Kernel>::value;
            }
        }  // namespace detail
    }      // namespace ompl_ext
}  // namespace terraplan

#endif
