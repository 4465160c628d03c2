#pragma once
#include <optional>
#include <string>
#include <vector>

namespace app {

// The in-app file browser (no native dialog is packaged): a modal with a path field, the folders
// and .json files of one folder, and OK / Cancel.
struct FileBrowser {
    // Open and SaveAs a scene (.json); Output: any output file (an export), every file listed;
    // Model: a model or point cloud to open (File > Open scene...), every file listed;
    // Import: a camera path of another tool (File > Import), every file listed.
    enum class Purpose { Open, SaveAs, Output, Model, Import };
    struct Entry {
        std::string name;
        bool folder = false;
    };
    Purpose purpose = Purpose::Open;
    bool requestOpen = false;   // open the modal this frame
    std::string folder;         // absolute folder being listed
    std::string pathField;      // what OK will use; typed or picked
    std::vector<Entry> entries; // folders first, then .json files, each sorted by name
    std::string listError;      // why the folder could not be listed
    bool showAllFiles = false;  // list every file, not only .json
};

// Start the browser for `purpose` in the folder of `startPath` (or the working folder) with the
// path field set to `startPath` (or the folder).
void openFileBrowser(FileBrowser& browser, FileBrowser::Purpose purpose, const std::string& startPath);
// What the browser's modal did this frame.
struct FileBrowserResult {
    std::optional<std::string> chosen;  // the absolute path, the frame OK is pressed
    bool cancelled = false;             // the frame Cancel (or Escape) closed it
};
// Draw the modal when it is open.
FileBrowserResult drawFileBrowser(FileBrowser& browser);

}  // namespace app
