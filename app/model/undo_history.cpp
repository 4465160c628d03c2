#include "model/undo_history.h"

#include <utility>

namespace app {

namespace {
const std::string kNoLabel;
}  // namespace

void UndoHistory::record(const campath::Document& before, std::string label) {
    undo_.push_back(Step{before, revision_, std::move(label)});
    if (undo_.size() > limit_) undo_.erase(undo_.begin());
    redo_.clear();
    revision_ = nextRevision_++;
}

bool UndoHistory::undo(campath::Document& live) {
    if (undo_.empty()) return false;
    redo_.push_back(Step{std::move(live), revision_, std::move(undo_.back().label)});
    live = std::move(undo_.back().document);
    revision_ = undo_.back().revision;
    undo_.pop_back();
    return true;
}

bool UndoHistory::redo(campath::Document& live) {
    if (redo_.empty()) return false;
    undo_.push_back(Step{std::move(live), revision_, std::move(redo_.back().label)});
    live = std::move(redo_.back().document);
    revision_ = redo_.back().revision;
    redo_.pop_back();
    return true;
}

const std::string& UndoHistory::undoLabel() const { return undo_.empty() ? kNoLabel : undo_.back().label; }
const std::string& UndoHistory::redoLabel() const { return redo_.empty() ? kNoLabel : redo_.back().label; }

void UndoHistory::clear() {
    undo_.clear();
    redo_.clear();
    revision_ = nextRevision_++;
}

}  // namespace app
