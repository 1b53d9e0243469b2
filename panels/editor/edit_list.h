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
  // How many first edits this list and `o` share as the same nodes (the
  // states of one editing history do; lists read apart share none). Costs
  // the lists' difference in length plus the edits after the shared part.
  size_t shared_prefix(const EditList& o) const {
    const Node *a = last_.get(), *b = o.last_.get();
    while (a && b && a->size > b->size) a = a->prev.get();
    while (a && b && b->size > a->size) b = b->prev.get();
    while (a && b && a != b) a = a->prev.get(), b = b->prev.get();
    return a && b ? a->size : 0;
  }
  // The edits after the first `n`, in the order they were made.
  std::vector<LayoutEdit> after(size_t n) const {
    std::vector<LayoutEdit> out(size() > n ? size() - n : 0);
    size_t i = out.size();
    for (const Node* x = last_.get(); x && i > 0; x = x->prev.get()) out[--i] = x->edit;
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
