#ifndef TERRAPLAN_APPS_VEHICLE_FILE_H
#define TERRAPLAN_APPS_VEHICLE_FILE_H

#include "apps/IniFile.h"
#include <terraplan/state_spaces/VehicleModel.h>

#include <string>

namespace terraplan
{
    namespace apps
    {
        /** \brief The vehicle described by the keys of \e section (a vehicle file's [vehicle], or
            bench's [vehicle]) of the INI file \e file:

            name (default \e defaultName), length and width [m] > 0 with rear_overhang [m] (the
            reference point, the rear axle centre, in front of the rear edge; 0 <= rear_overhang <=
            length; default length / 4), or instead of those three a convex counter-clockwise
            footprint "x,y x,y ..." in the body frame [m] (x forward, y left; length and width are
            then its bounding box); turning_radius 0.01 to 1e6 [m]; reverse true|false (default false);
            reverse_factor 1 to 1000 (default 2); max_grade and max_roll [rise/run] > 0 (default:
            no limit); length, width, rear_overhang and footprint coordinates at most 1000 m.

            Throws std::invalid_argument "FILE:LINE: [vehicle] KEY: PROBLEM" (no LINE for a
            missing key): a missing or non-positive length, width or radius, an unknown key, a bad
            number or boolean, a non-convex footprint, a reverse factor below 1. */
        state_spaces::VehicleModel vehicleFromSection(const IniSection &section, const std::string &file,
                                                      const std::string &defaultName);

        /** \brief The vehicle file \e path: an INI file with one [vehicle] section
            (vehicleFromSection, the name defaulting to the file's stem). Throws std::invalid_argument
            naming the file when it cannot be read, has another section or no [vehicle]. */
        state_spaces::VehicleModel readVehicleFile(const std::string &path);

        /** \brief Why \e path cannot be a vehicle file before it is read (empty, a folder,
            unreadable), naming no option or file of its own; "" when it can be opened. For a
            config to report at its own line (bench's vehicle = FILE). */
        std::string vehicleFileProblem(const std::string &path);

        /** \brief What `--vehicle TEXT` and bench's `vehicle = TEXT` name: a built-in first
            ("car", "point"), else a vehicle file (readVehicleFile). */
        state_spaces::VehicleModel vehicleArgument(const std::string &text);

        /** \brief The vehicle file's format, as plan --help and bench --help print it. */
        const char *vehicleFileFormat();
    }  // namespace apps
}  // namespace terraplan

#endif
