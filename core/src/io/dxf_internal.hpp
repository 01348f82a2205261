// Internal pieces of the DXF reader (io::readDxf), shared by its three files:
//   dxf_groups.cpp  the group-code pairs of an ASCII DXF file, its sections and entity records, with the
//                   line of every group (libdime keeps no line numbers) and full double precision;
//   dxf_dime.cpp    libdime's parse of the entities, fed a sanitised copy it cannot choke or crash on;
//   dxf.cpp         boundary elements from the entities, chained into loops.
// Why the split: Debian's libdime (0.20111205) stores every real number as `float` (dxfdouble is float
// in its Basic.h) and aborts, overflows a stack buffer or throws std::bad_array_new_length on inputs
// that current CAD tools or a fuzzer produce. It is used for what it does reliably (entity structure,
// POLYLINE/VERTEX/SEQEND grouping, flags, degree, paper space); the numbers come from the groups.
#pragma once

#include <cstddef>
#include <matmesh/io.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace matmesh::io::dxf {

/// One group-code pair. `line` is the 1-based line of the code; the value is on the next line.
struct Group {
  int code = 0;
  std::string_view value;
  int line = 0;
};

/// One entity: its groups are groups[begin, end), the first being (0, name). A POLYLINE owns the
/// VERTEX records that follow it up to its SEQEND (indices into the record list).
struct Record {
  std::string_view name;
  size_t begin = 0, end = 0;
  int line = 0;  // line of the entity's name
  std::vector<size_t> vertices;
};

/// The entity records of the ENTITIES section(s) in file order (VERTEX records are listed too, and
/// referenced from their POLYLINE). BLOCKS, HEADER, CLASSES, TABLES and OBJECTS are skipped whole.
struct File {
  std::vector<Group> groups;
  std::vector<Record> records;
};

/// Splits the text into group-code pairs and the ENTITIES section into records. Accepts LF, CRLF and
/// CR line ends and a UTF-8 byte order mark. Throws Error("NAME: what at line N") for empty or
/// binary files, bad group codes, truncation (a code without a value, a section without ENDSEC, no EOF).
File parseFile(std::string_view text, const std::string& name);

/// The value of a group as a finite real, an integer, or trimmed text; throws Error naming the line
/// on anything else (NaN and infinity included).
double toReal(const Group& g, const std::string& name);
long toInteger(const Group& g, const std::string& name);
std::string_view trimmed(std::string_view s);

/// What libdime made of one entity. `record` indexes File::records.
struct DimeEntity {
  enum class Kind { Line, Arc, Circle, LWPolyline, Polyline, Spline, Ellipse };
  size_t record = 0;
  Kind kind = Kind::Line;
  bool paper_space = false;
  bool closed = false;           // polylines: flag 1
  bool periodic = false;         // SPLINE: flag 2
  bool not_planar = false;       // POLYLINE: a 3D polyline, polygon mesh or polyface mesh
  int degree = 0;                // SPLINE
  std::vector<size_t> vertices;  // POLYLINE: its outline's vertices (not spline-frame points), as records
};

/// Runs libdime over a sanitised copy of the supported entities (LINE, ARC, CIRCLE, LWPOLYLINE,
/// POLYLINE and its VERTEX records, SPLINE, ELLIPSE): only their structural groups, with values
/// already checked, so dime neither rejects nor crashes on them. Returns dime's entities in file order
/// (VERTEX records only through their POLYLINE).
std::vector<DimeEntity> readWithDime(const File& file, const std::string& name);

}  // namespace matmesh::io::dxf
