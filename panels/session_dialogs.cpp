#include "session_dialogs.h"

#include <imgui.h>

namespace holo::panels {
namespace {

// Escape pressed, but not the press that opened the dialog (Escape quits:
// with unsaved edits the question opens in that same frame and would be
// cancelled at once).
bool escape_pressed() {
  return !ImGui::IsWindowAppearing() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
}

bool enter_pressed() {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
}

void recovery_dialog(PanelState& f, UiRequests& r) {
  if (f.recovery.empty()) return;
  if (!ImGui::IsPopupOpen("Recover unsaved edits?")) ImGui::OpenPopup("Recover unsaved edits?");
  if (!ImGui::BeginPopupModal("Recover unsaved edits?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::TextUnformatted("Edits of this scan were not saved when holorecon last stopped.");
  ImGui::TextDisabled("%s", f.recovery.c_str());
  // Enter recovers: the answer that loses nothing is the one a key gives.
  if (ImGui::Button("Recover (Enter)") || enter_pressed()) r.recover = UiRequests::kYes;
  ImGui::SameLine();
  if (ImGui::Button("Discard")) r.recover = UiRequests::kNo;
  if (r.recover != UiRequests::kNone) {
    f.recovery.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// A session of the scan just opened: Enter opens it (the answer that loses
// nothing), Escape keeps the scan alone (Save then asks before replacing it).
void offered_dialog(PanelState& f, UiRequests& r) {
  if (f.offered_session.empty()) return;
  if (!ImGui::IsPopupOpen("Open its session?")) ImGui::OpenPopup("Open its session?");
  if (!ImGui::BeginPopupModal("Open its session?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  ImGui::TextUnformatted("A session of this scan is saved:");
  ImGui::TextDisabled("%s", f.offered_session.c_str());
  if (ImGui::Button("Open the session (Enter)") || enter_pressed()) r.offered = UiRequests::kYes;
  ImGui::SameLine();
  if (ImGui::Button("The scan alone (Esc)") || escape_pressed()) r.offered = UiRequests::kNo;
  if (r.offered != UiRequests::kNone) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void unsaved_dialog(PanelState& f, UiRequests& r) {
  if (f.pending.empty()) return;
  if (!ImGui::IsPopupOpen("Unsaved edits")) ImGui::OpenPopup("Unsaved edits");
  if (!ImGui::BeginPopupModal("Unsaved edits", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s has unsaved edits.", f.session_path.c_str());
  ImGui::Text("%s", f.pending == "quit" ? "Save them before quitting?"
                                        : "Save them before opening another file?");
  // Enter saves, Escape cancels; dropping the edits takes the button.
  if (ImGui::Button("Save (Enter)") || enter_pressed()) r.unsaved = UiRequests::kYes;
  ImGui::SameLine();
  if (ImGui::Button("Discard")) r.unsaved = UiRequests::kNo;
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || escape_pressed()) r.unsaved = UiRequests::kCancel;
  if (r.unsaved != UiRequests::kNone) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// Save As, Export or Screenshot onto a file that is there already (and that
// this editor did not write): replace it only on the button; Escape (or
// Cancel) keeps it. No key replaces: the answer a key gives loses nothing.
void replace_dialog(PanelState& f, UiRequests& r) {
  if (f.replace_what.empty()) return;
  if (!ImGui::IsPopupOpen("Replace file?")) ImGui::OpenPopup("Replace file?");
  if (!ImGui::BeginPopupModal("Replace file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s is there already.", f.replace_path.c_str());
  ImGui::TextUnformatted("Replace it? What it holds now is lost.");
  if (ImGui::Button("Replace")) r.replace = UiRequests::kYes;
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)") || escape_pressed()) r.replace = UiRequests::kCancel;
  if (r.replace != UiRequests::kNone) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace

void session_dialogs(PanelState& f, UiRequests& r) {
  offered_dialog(f, r);
  if (!f.offered_session.empty()) return;  // one question at a time
  recovery_dialog(f, r);
  unsaved_dialog(f, r);
  replace_dialog(f, r);
}

}  // namespace holo::panels
