/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

Description
    Turns an OpenFOAM dictionary (read with OpenFOAM's own parser, so that
    #include, $variables and the usual syntax work) into the JSON tree the
    Rust engine deserializes, and a map from dotted entry path to the line
    where the entry starts, so the engine's errors can name file and line.

    Values: a single number becomes a JSON number, a word or string a JSON
    string, a parenthesised list (optionally with OpenFOAM's count prefix)
    a JSON array, several tokens an array of them.

SourceFiles
    dictionaryToJson.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryToJson_H
#define dictionaryToJson_H

#include "dictionary.H"

namespace Foam
{

//- The dictionary as JSON text
std::string dictionaryToJson(const dictionary& dict);

//- A JSON object {"a.b.c": line, ...} with the start line of every entry
std::string dictionaryEntryLines(const dictionary& dict);

} // End namespace Foam

#endif

// ************************************************************************* //
