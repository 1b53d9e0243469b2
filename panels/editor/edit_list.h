// The technician's outline edits as the editor keeps them: a list shared
// between the states on the undo stack. Each state used to hold its own
// copy, so n edits cost n^2 in memory and time (4000 corner inserts: 1.6 GB,
// 36 s); a new edit is one node pointing at the list before it, and a copy
// of the state shares every node.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "layout/layout_edits.h"

namespace holo::panels {

class EditList {
 public:
  EditList() = default;
  EditList(const std::vector<LayoutEdit>& edits) {  // NOLINT: a list read from a file
    for (const LayoutEdit& e : edits) push_back(e);
  }
  EditList(const EditList&) = default;
  EditList(EditList&&) noexcept = default;
  // The list given up is unlinked as clear() does, not by recursion.
  EditList& operator=(const EditList& o) {
    if (this != &o) {
      std::shared_ptr<Node> keep = o.last_;
      clear();
      last_ = std::move(keep);
    }
    return *this;
  }
  EditList& operator=(EditList&& o) noexcept {
    if (this != &o) {
      std::shared_ptr<Node> keep = std::move(o.last_);
      clear();
      last_ = std::move(keep);
    }
    return *this;
  }
  ~EditList() { clear(); }

  void push_back(const LayoutEdit& e) {
    last_ = std::make_shared<Node>(Node{e, last_, size() + 1});
  }
  // Unlinks node by node: a long list's destructors would otherwise recurse
  // once per edit (a stack overflow at a few hundred thousand).
  void clear() {
    while (last_ && last_.use_count() == 1) last_ = std::move(last_->prev);
    last_.reset();
  }
  size_t size() const { return last_ ? last_->size : 0; }
  // The latest edit (the list is not empty).
  const LayoutEdit& back() const { return last_->edit; }
  bool empty() const { return !last_; }
  // In the order they were made.
  std::vector<LayoutEdit> to_vector() const {
    std::vector<LayoutEdit> out(size());
    size_t i = out.size();
    for (const Node* n = last_.get(); n; n = n->prev.get()) out[--i] = n->edit;
    return out;
  }
  // Shared lists are equal at once; others edit by edit.
  bool operator==(const EditList& o) const {
    if (last_ == o.last_) return true;
    if (size() != o.size()) return false;
    for (const Node *a = last_.get(), *b = o.last_.get(); a && a != b;
         a = a->prev.get(), b = b->prev.get())
      if (!(a->edit == b->edit)) return false;
    return true;
  }

 private:
  struct Node {
    LayoutEdit edit;
    std::shared_ptr<Node> prev;
    size_t size;
  };
  std::shared_ptr<Node> last_;
};

}  // namespace holo::panels
