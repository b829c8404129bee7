#ifndef TERRAPLAN_IMAGERY_SURFACE_RULES_H
#define TERRAPLAN_IMAGERY_SURFACE_RULES_H

#include <terraplan/imagery/SurfaceClass.h>
#include <terraplan/imagery/SurfaceFeatures.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace terraplan
{
    namespace imagery
    {
        /** \brief A half-open range [lo, hi) of a feature; lo may be -inf, hi +inf. */
        struct FeatureRange
        {
            double lo{-HUGE_VAL};  ///< included
            double hi{HUGE_VAL};   ///< excluded
            /** \brief Whether \e v lies in [lo, hi) (never for NaN). */
            bool contains(double v) const { return v >= lo && v < hi; }
        };

        /** \brief One line of a rules file: a class and the feature ranges it takes. */
        struct SurfaceRule
        {
            SurfaceClass surface;  ///< name, weight, colour
            /** \brief Per feature (by enum value): its range, or none (any value). */
            std::array<std::optional<FeatureRange>, FEATURE_COUNT> ranges;
            int line{0};  ///< its line in the file
            /** \brief Whether the features \e v (by enum value) fall in every range of the rule. */
            bool matches(const std::array<float, FEATURE_COUNT> &v) const;
        };

        /** \brief A rules file: feature ranges -> class name, weight, colour; first match wins,
            as in legends. One rule a line:

                NAME WEIGHT R,G,B [FEATURE=LO..HI ...]   # comment

            WEIGHT is a number > 0 or `blocked`; R,G,B the preview colour (0-255 each); FEATURE
            one of ndvi, exg, vari, brightness, texture, width, slope; LO..HI a half-open range
            [LO, HI) with -inf and inf allowed; a feature a rule does not name takes any value.
            The rules must partition the space of the features they name, from each feature's
            least value (featureLeast: -1 for the indices, 0 for the others) to +inf: a point
            that two rules take (overlap) or none takes (gap) is refused, naming FILE:LINE and
            the place. (So a top range ends at inf: ndvi can be exactly 1.) */
        class SurfaceRules
        {
        public:
            /** \brief The rules of \e text (read from \e source, for messages); throws MapError
                "source:LINE: problem" for a malformed line, a gap or an overlap. */
            static SurfaceRules parse(const std::string &text, const std::string &source);
            /** \brief parse() of the file \e path. */
            static SurfaceRules fromFile(const std::string &path);

            /** \brief The rules, in file order. */
            const std::vector<SurfaceRule> &rules() const { return rules_; }
            /** \brief The features any rule names, in enum order. */
            std::vector<Feature> features() const;
            /** \brief Where the rules came from. */
            const std::string &source() const { return source_; }

            /** \brief The class of every road pixel of \e f (the first rule that matches; NO_CLASS
                when a feature is NaN). Throws MapError naming the rules file and the line of the
                first rule that names a feature \e f lacks (ndvi without a near-infrared band,
                slope without a DEM). */
            Classification classify(const SurfaceFeatures &f) const;

        private:
            std::vector<SurfaceRule> rules_;
            std::string source_;
        };
    }  // namespace imagery
}  // namespace terraplan

#endif
