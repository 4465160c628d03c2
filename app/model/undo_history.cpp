#include "model/undo_history.h"

#include <utility>

namespace app {

void UndoHistory::record(const campath::Document& before) {
    undo_.push_back(Step{before, revision_});
    if (undo_.size() > limit_) undo_.erase(undo_.begin());
    redo_.clear();
    revision_ = nextRevision_++;
}

bool UndoHistory::undo(campath::Document& live) {
    if (undo_.empty()) return false;
    redo_.push_back(Step{std::move(live), revision_});
    live = std::move(undo_.back().document);
    revision_ = undo_.back().revision;
    undo_.pop_back();
    return true;
}

bool UndoHistory::redo(campath::Document& live) {
    if (redo_.empty()) return false;
    undo_.push_back(Step{std::move(live), revision_});
    live = std::move(redo_.back().document);
    revision_ = redo_.back().revision;
    redo_.pop_back();
    return true;
}

void UndoHistory::clear() {
    undo_.clear();
    redo_.clear();
    revision_ = nextRevision_++;
}

}  // namespace app
