#pragma once
// How many threads a software render runs on, one rule for SoftwareRenderer and
// StageTimer.
namespace phongdiff::software {

// RenderOptions::threads made a thread count: 0 is one per hardware thread, and at most
// 256 (more cannot help: a 512-row image has 16 bands; they would only exhaust resources).
// Throws core::OptionError for a negative count.
int renderThreads(int requested);

}  // namespace phongdiff::software
