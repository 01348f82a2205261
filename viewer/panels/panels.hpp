// The Dear ImGui panels, one a file (Tracy's TracyView_*.cpp): each is a function of the viewer's state
// that draws itself and calls the viewer's commands. The side panel stacks File, Stage, Offsets, Tuning,
// Subdomains, Mesh, Inspector, Layers and Draw as collapsing sections (a stage's own only while it is
// shown); the menu bar, the status bar, the help window and
// the message banner stand alone. A stage adds its own panel file here.
#pragma once

namespace matmesh::viewer {

class Viewer;

/// The main menu bar; returns its height in ImGui units.
float menuBar(Viewer& v);
/// The status line at the bottom (pointer coordinates, zoom, document, frame time, last message);
/// returns its height in ImGui units.
float statusBar(Viewer& v);
/// File section: path field, folder listing, samples, recent files, save and export.
void filePanel(Viewer& v);
/// Layers section: visibility, colour and width per layer, grouped by stage.
void layersPanel(Viewer& v);
/// Inspector section: the hovered or selected boundary element, MA branch, branch point or Voronoi
/// region, and a list of all elements whose rows highlight in the canvas when hovered.
void inspectorPanel(Viewer& v);
/// Draw section: the draw mode's tools and the validator's verdict.
void drawPanel(Viewer& v);
/// Stage section: the stage shown, the medial axis parameters, its busy indicator and timing, the
/// legend of the mat stage.
void stagePanel(Viewer& v);
/// Offsets section (offsets stage): the offset distance, playback, events.
void offsetsPanel(Viewer& v);
/// Tuning section (subdomains and mesh stages): the processing rules' and the mesh's parameters.
void tuningPanel(Viewer& v);
/// Subdomains section: fill by sides or length scale, before or after the rules, the rules' legend.
void subdomainsPanel(Viewer& v);
/// Mesh section: the quality measure and its colour bar, histogram, and the worst triangles.
void meshPanel(Viewer& v);
/// The shortcuts window (F1).
void helpPanel(Viewer& v);
/// Messages over the canvas: the reader's error for a file that failed, the medial axis engine's, the
/// validator's for a drawing.
void messageBanner(Viewer& v);

}  // namespace matmesh::viewer
