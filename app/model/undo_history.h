#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "campath/document.h"

namespace app {

// Undo and redo of whole-document snapshots. Pure (no GUI): the editor records the document as it
// was before each edit; undo swaps the live document with the newest snapshot. Every document state
// carries a revision number, so "unsaved changes" is revision() != the revision last saved.
class UndoHistory {
public:
    // At most `limit` (>= 1) undo steps are kept; the oldest are dropped first.
    explicit UndoHistory(std::size_t limit = 500) : limit_(limit < 1 ? 1 : limit) {}

    // An edit has just turned `before` (the document as it was) into a new live document: push
    // `before`, drop the redo steps, and give the live document a new revision. `label` names the
    // edit for the status bar ("velocity of key 2"; see edit_description.h).
    void record(const campath::Document& before, std::string label = {});
    // Replace `live` by the newest undo snapshot (pushing `live` onto the redo stack).
    // Returns false and leaves `live` alone when there is nothing to undo.
    bool undo(campath::Document& live);
    // The reverse of undo().
    bool redo(campath::Document& live);
    // Forget every step (a new or opened document); the live document gets a new revision.
    void clear();

    // The label of the edit undo() would revert / redo() would repeat ("" when none).
    const std::string& undoLabel() const;
    const std::string& redoLabel() const;

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::size_t undoCount() const { return undo_.size(); }
    std::size_t redoCount() const { return redo_.size(); }
    // Identity of the live document state; equal revisions mean equal documents.
    std::uint64_t revision() const { return revision_; }

private:
    struct Step {
        campath::Document document;
        std::uint64_t revision = 0;
        std::string label;  // the edit from this snapshot to the next state (undo) / back (redo)
    };
    std::vector<Step> undo_;
    std::vector<Step> redo_;
    std::size_t limit_;
    std::uint64_t revision_ = 1;
    std::uint64_t nextRevision_ = 2;
};

}  // namespace app
