// libdime's part of the DXF reader: it parses the entities and tells their kind, flags, spline degree,
// paper-space flag and which VERTEX records make up each POLYLINE (skipping spline-frame points).
//
// What Debian's libdime 0.20111205 cannot do, found by feeding it files from ezdxf and a fuzzer:
// - it reads all reals as `float` (Basic.h: `typedef float dxfdouble`): 100000.1 comes back as
//   100000.1015625, too coarse for tolerances relative to a drawing's size, so reals are read here from
//   the group text instead;
// - it types values by group code and aborts the whole file on a value outside that type's range, e.g.
//   an XRECORD in OBJECTS with group 280 = 200 (read as int8) or 70 = 40000 (int16): "DXF loading
//   failed", nothing read;
// - it overflows a 512-byte stack buffer on a number longer than that, allocates a SPLINE's arrays
//   from its declared counts (a negative count throws std::bad_array_new_length out of the library,
//   a count given after the values leaves a null array) and keeps no line numbers;
// - ~dimeUnknownEntity frees its name, allocated with new[], with delete (AddressSanitizer's
//   alloc-dealloc-mismatch on every SEQEND, which dime keeps as an unknown entity); its memory pool,
//   the way around that, hands out objects misaligned for their type (UBSan); hence dime is sent no
//   entity it does not know: a POLYLINE goes without its "vertices follow" flag and SEQEND, its
//   VERTEX entities standalone after it, and the grouping is the one dxf_groups.cpp found.
// Dime therefore gets a sanitised copy: the supported entities only, each reduced to its structural groups
// with values already checked, and tagged with its record index in group 5 (the handle) so that its
// result can be matched with the groups and their lines.
#include <dime/Input.h>
#include <dime/Model.h>
#include <dime/entities/LWPolyline.h>
#include <dime/entities/Polyline.h>
#include <dime/entities/Spline.h>
#include <dime/entities/Vertex.h>
#include <dime/sections/EntitiesSection.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "dxf_internal.hpp"

namespace matmesh::io::dxf {
namespace {

bool isSupported(std::string_view n) {
  return n == "LINE" || n == "ARC" || n == "CIRCLE" || n == "LWPOLYLINE" || n == "POLYLINE" ||
         n == "SPLINE" || n == "ELLIPSE";
}

// Appends the structural groups of one record: 5 (our tag), 67 (paper space), 70 (flags), 71 (degree).
void emit(std::string& out, const File& file, size_t index, const std::string& name) {
  const Record& rec = file.records[index];
  out += "0\n";
  out += rec.name;
  out += "\n5\n";
  char tag[32];
  std::snprintf(tag, sizeof tag, "%zX", index);
  out += tag;
  out += '\n';
  for (size_t k = rec.begin + 1; k < rec.end; ++k) {
    const Group& g = file.groups[k];
    const bool wanted = g.code == 67 || g.code == 70 || (g.code == 71 && rec.name == "SPLINE");
    if (!wanted) continue;
    const long v = toInteger(g, name);
    // dime reads these as 16-bit integers and gives up on the whole file beyond that range.
    if (v < -32768 || v > 32767)
      throw Error(name + ": " + std::string(rec.name) + " group " + std::to_string(g.code) + " value " +
                  std::to_string(v) + " out of range at line " + std::to_string(g.line + 1));
    out += std::to_string(g.code) + "\n" + std::to_string(v) + "\n";
  }
}

size_t tagOf(const dimeEntity* e) {
  dimeParam p;
  if (!e->getRecord(5, p) || p.string_data == nullptr) return SIZE_MAX;
  return std::strtoull(p.string_data, nullptr, 16);
}

}  // namespace

std::vector<DimeEntity> readWithDime(const File& file, const std::string& name) {
  std::string text = "0\nSECTION\n2\nENTITIES\n";
  for (size_t i = 0; i < file.records.size(); ++i) {
    const Record& rec = file.records[i];
    if (!isSupported(rec.name)) continue;
    emit(text, file, i, name);
    for (size_t v : rec.vertices) emit(text, file, v, name);
  }
  text += "0\nENDSEC\n0\nEOF\n";

  std::unique_ptr<FILE, int (*)(FILE*)> stream(fmemopen(text.data(), text.size(), "rb"), &std::fclose);
  if (!stream) throw Error(name + ": cannot open an in-memory stream for libdime");
  dimeModel model;
  {
    dimeInput in;  // must not outlive the stream; it does not close a handle it did not open
    if (!in.setFileHandle(stream.get()) || !model.read(&in))
      throw Error(name + ": libdime could not read the entities (line " +
                  std::to_string(in.getFilePosition()) + " of its sanitised input)");
  }

  auto* section = static_cast<dimeEntitiesSection*>(model.findSection("ENTITIES"));
  const int n = section ? section->getNumEntities() : 0;
  std::vector<int> vertex_flags(file.records.size(), 0);
  for (int i = 0; i < n; ++i) {
    const dimeEntity* e = section->getEntity(i);
    const size_t r = tagOf(e);
    if (e->typeId() == dimeBase::dimeVertexType && r < file.records.size())
      vertex_flags[r] = static_cast<const dimeVertex*>(e)->getFlags();
  }
  std::vector<DimeEntity> out;
  for (int i = 0; i < n; ++i) {
    const dimeEntity* e = section->getEntity(i);
    DimeEntity d;
    d.record = tagOf(e);
    if (d.record >= file.records.size()) continue;  // not one of ours (cannot happen with the tags we wrote)
    switch (e->typeId()) {
      case dimeBase::dimeLineType:
        d.kind = DimeEntity::Kind::Line;
        break;
      case dimeBase::dimeArcType:
        d.kind = DimeEntity::Kind::Arc;
        break;
      case dimeBase::dimeCircleType:
        d.kind = DimeEntity::Kind::Circle;
        break;
      case dimeBase::dimeEllipseType:
        d.kind = DimeEntity::Kind::Ellipse;
        break;
      case dimeBase::dimeLWPolylineType:
        d.kind = DimeEntity::Kind::LWPolyline;
        d.closed = (static_cast<const dimeLWPolyline*>(e)->getFlags() & 1) != 0;
        break;
      case dimeBase::dimeSplineType: {
        const auto* s = static_cast<const dimeSpline*>(e);
        d.kind = DimeEntity::Kind::Spline;
        d.periodic = (s->getFlags() & dimeSpline::PERIODIC) != 0;
        d.degree = s->getDegree();
        break;
      }
      case dimeBase::dimePolylineType: {
        const auto* p = static_cast<const dimePolyline*>(e);
        d.kind = DimeEntity::Kind::Polyline;
        d.closed = (p->getFlags() & dimePolyline::CLOSED) != 0;
        d.not_planar = (p->getFlags() & (dimePolyline::IS_POLYLINE_3D | dimePolyline::IS_POLYMESH_3D |
                                         dimePolyline::IS_POLYFACE_MESH)) != 0;
        // Spline-fit polylines list their frame's control points as vertices too; the outline is
        // the fitted vertices.
        for (size_t v : file.records[d.record].vertices)
          if (!(vertex_flags[v] & dimeVertex::FRAME_CONTROL_POINT)) d.vertices.push_back(v);
        break;
      }
      default:
        continue;  // not one we sent
    }
    d.paper_space = (e->getEntityFlags() & FLAG_PAPERSPACE) != 0;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace matmesh::io::dxf
