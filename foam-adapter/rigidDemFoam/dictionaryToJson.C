/*---------------------------------------------------------------------------*\
  rigidDemFoam: CFD-DEM with exact (RIGID) wall contact for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of rigidDemFoam, licensed GPL-3.0-or-later (see LICENSE).
    It links OpenFOAM (GPL-3.0-or-later) but contains none of its source.

\*---------------------------------------------------------------------------*/

#include "dictionaryToJson.H"
#include "ITstream.H"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

void writeJsonString(std::ostringstream& os, const std::string& s)
{
    os << '"';
    for (const char c : s)
    {
        switch (c)
        {
            case '"':  os << "\\\""; break;
            case '\\': os << "\\\\"; break;
            case '\n': os << "\\n"; break;
            case '\t': os << "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20)
                {
                    os << ' ';
                }
                else
                {
                    os << c;
                }
        }
    }
    os << '"';
}


void writeScalar(std::ostringstream& os, const Foam::scalar x)
{
    if (std::isfinite(x))
    {
        os << std::setprecision(std::numeric_limits<double>::max_digits10) << x;
    }
    else
    {
        // Not representable in JSON: let the engine report a wrong value.
        writeJsonString(os, x != x ? "nan" : (x > 0 ? "inf" : "-inf"));
    }
}


bool isOpen(const Foam::token& t)
{
    return
        t.isPunctuation()
     && (
            t.pToken() == Foam::token::BEGIN_LIST
         || t.pToken() == Foam::token::BEGIN_SQR
        );
}


bool isClose(const Foam::token& t)
{
    return
        t.isPunctuation()
     && (
            t.pToken() == Foam::token::END_LIST
         || t.pToken() == Foam::token::END_SQR
        );
}


// Write the value that starts at tokens[i]; advance i past it.
void writeValue
(
    std::ostringstream& os,
    const Foam::ITstream& tokens,
    Foam::label& i
)
{
    const Foam::token& t = tokens[i];

    // OpenFOAM's counted list "3(a b c)": the count is implied by the list
    if (t.isLabel() && i + 1 < tokens.size() && isOpen(tokens[i + 1]))
    {
        ++i;
        writeValue(os, tokens, i);
        return;
    }

    if (isOpen(t))
    {
        os << '[';
        ++i;
        bool first = true;
        while (i < tokens.size() && !isClose(tokens[i]))
        {
            if (!first) os << ',';
            first = false;
            writeValue(os, tokens, i);
        }
        os << ']';
        ++i;    // past the closing bracket
        return;
    }

    if (t.isLabel())
    {
        os << t.labelToken();
    }
    else if (t.isScalar())
    {
        writeScalar(os, t.scalarToken());
    }
    else if (t.isWord())
    {
        writeJsonString(os, t.wordToken());
    }
    else if (t.isStringType())
    {
        writeJsonString(os, t.stringToken());
    }
    else if (t.isBool())
    {
        os << (t.boolToken() ? "true" : "false");
    }
    else
    {
        std::ostringstream what;
        what << t.info();
        writeJsonString(os, what.str());
    }
    ++i;
}


void writeEntryValue(std::ostringstream& os, const Foam::ITstream& tokens)
{
    if (tokens.size() == 0)
    {
        os << "null";
        return;
    }

    // one value, or several values forming an array
    Foam::label i = 0;
    std::ostringstream first;
    writeValue(first, tokens, i);
    if (i >= tokens.size())
    {
        os << first.str();
        return;
    }
    os << '[' << first.str();
    while (i < tokens.size())
    {
        os << ',';
        writeValue(os, tokens, i);
    }
    os << ']';
}


void writeDict(std::ostringstream& os, const Foam::dictionary& dict)
{
    os << '{';
    bool first = true;
    for (const Foam::entry& e : dict)
    {
        if (!first) os << ',';
        first = false;
        writeJsonString(os, e.keyword());
        os << ':';
        if (e.isDict())
        {
            writeDict(os, e.dict());
        }
        else
        {
            writeEntryValue(os, e.stream());
        }
    }
    os << '}';
}


void writeLines
(
    std::ostringstream& os,
    const Foam::dictionary& dict,
    const std::string& prefix,
    bool& first
)
{
    for (const Foam::entry& e : dict)
    {
        const std::string path =
            prefix.empty() ? std::string(e.keyword()) : prefix + "." + e.keyword();
        // an empty dictionary has no line of its own (-1): leave it out
        if (e.startLineNumber() >= 0)
        {
            if (!first) os << ',';
            first = false;
            writeJsonString(os, path);
            os << ':' << e.startLineNumber();
        }
        if (e.isDict())
        {
            writeLines(os, e.dict(), path, first);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::string Foam::dictionaryToJson(const dictionary& dict)
{
    std::ostringstream os;
    writeDict(os, dict);
    return os.str();
}


std::string Foam::dictionaryEntryLines(const dictionary& dict)
{
    std::ostringstream os;
    os << '{';
    bool first = true;
    writeLines(os, dict, "", first);
    os << '}';
    return os.str();
}


// ************************************************************************* //
