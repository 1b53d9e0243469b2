// The two questions the editor asks about a session: a crashed session's
// autosave found when its scan is opened (recover it or discard it), and
// unsaved edits when the user quits or opens another file (save, discard or
// cancel); and, before Save As, Export or Screenshot replace a file that is
// there already, whether to. Modal ImGui popups; the answer comes back in
// UiRequests.
#pragma once

#include "editor_panels.h"

namespace holo::panels {

void session_dialogs(PanelState& f, UiRequests& r);

}  // namespace holo::panels
