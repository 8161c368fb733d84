// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SlicerMarkupsJson.h
 * @brief The JSON side of vtkSlicerMarkupsReader: parses a markups file (.mrk.json) with VTK's
 *        nlohmann json and hands each markup's values to the core (SlicerMarkups.h) in plain
 *        structs.
 */
#ifndef MitralKit_SlicerMarkupsJson_h
#define MitralKit_SlicerMarkupsJson_h

#include "SlicerMarkups.h"

#include <string>
#include <vector>

namespace mitral
{
/// The entries of the "markups" list of the markups file @p text (named @p file in messages),
/// NaN, Infinity and -Infinity values accepted. False, with @p error naming the problem, when
/// the text is not JSON (with the line and column in the file as written), or has no
/// non-empty "markups" list.
bool ParseMarkupsJson(const std::string& text,
                      const std::string& file,
                      std::vector<MarkupDescription>& markups,
                      std::string* error);
}

#endif
