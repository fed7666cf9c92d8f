#pragma once
// The options of every subcommand that reads a sequence, for sequences that are recordings (bags, pcaps).
#include <CLI/CLI.hpp>
#include <string>

#include "core/io/recording.hpp"

namespace canyon::cli {

void add_recording_options(CLI::App& app, RecordingOptions& options);

// Shows the opening's indexing pass as progress on stderr when it lasts more than half a second.
void show_index_progress(RecordingOptions& options, const std::string& what);

// Prints the recording's warnings (a bag cut off mid-write) once, on stderr.
void print_recording_warnings(const Recording& recording, const char* command);

}  // namespace canyon::cli
