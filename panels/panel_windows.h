// The editor's windows, one file each (pipeline_window.cpp, ...), drawn in
// order by draw_editor_panels (editor_panels.cpp). Each draws the state and
// the panel model and adds what the user asked for to the requests.
#pragma once

#include "editor_panels.h"

namespace holo::panels {

void pipeline_panel(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                    bool can_undo, bool can_redo);
void params_window(const EditorState& s, const PanelState& f, UiRequests& r, int height);
void segments_window(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                     int width, int height);
void objects_window(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                    int width, int height);
void stats_window(const PanelModel& m, PanelState& f, UiRequests& r, int width, int height);
void legend_window(const EditorState& s, const PanelModel& m, bool plan, int width, int height);
void open_window(PanelState& f, UiRequests& r);
void help_window(PanelState& f);

}  // namespace holo::panels
