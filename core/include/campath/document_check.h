#pragma once
#include "campath/camera_path.h"
#include "campath/diagnostic.h"
#include "campath/document.h"

namespace campath {

// The one judgement of a document that both the CLI (info, sample, export, render) and the editor
// (status bar, Save) use: every value against its valid range (validateDocument), then the
// problems of its bake (CameraPath::diagnostics: segments that never arrive, pins that cannot
// hold, ambiguous turns). `baked` must be the bake of `document` (CameraPath(document) or kept
// up to date with it). Errors mean "the CLI refuses this file"; warnings do not.
Diagnostics checkDocument(const Document& document, const CameraPath& baked);

}  // namespace campath
