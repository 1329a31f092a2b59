#pragma once
// Verilator's code coverage of the RTL blocks (docs/rtl.md, "Code coverage"): the coverage
// file a run with --rtl-coverage writes (Verilator's own format, "# SystemC::Coverage-3",
// which verilator_coverage reads and annotates), read back, merged over a regression's
// seeds, and summarized per block: its line and branch points hit, and its toggle points
// that changed (Verilator 5.006 counts each change of a bit, not rises and falls apart;
// the transactors zero the counts as the blocks leave reset, rtl/code_coverage_data.h). A point is
// a point of a module: Verilator counts every instance of a module with the same parameters in one
// counter (the writer's and the reader's vertex history alike), and the pipelines that run a block
// count into the same points.

#include <cstdint>
#include <string>
#include <vector>

namespace hsvsim::report {

// One coverage point: Verilator's name for it, its keys and values but the hierarchy
// ("\001f\002file\001l\00242..."); the hierarchy from the block's top module on, its
// instances' combined ("delay_stream.*" for "h.delay_stream.block.delay_stream.writer.history"
// and "hdb.delay_stream.block.delay_stream.reader.history"); and its count.
struct CodeCoveragePoint {
  std::string name;
  std::string hier;
  std::uint64_t count = 0;
};
using CodeCoverage = std::vector<CodeCoveragePoint>;

// Reads Verilator's coverage data (the text of a file, per instance as
// rtl/code_coverage_data.h writes it, or a file formatCodeCoverage wrote), the instances of a
// point summed; throws config::InputError naming `where` (a file) and the line that is wrong.
CodeCoverage parseCodeCoverage(const std::string& text, const std::string& where);
// Reads a coverage file, as parseCodeCoverage does.
CodeCoverage readCodeCoverage(const std::string& path);
// The data in Verilator's format, points in name order, each with its combined hierarchy.
std::string formatCodeCoverage(const CodeCoverage& points);

// Adds `from`'s counts to `into`, point by point (by name); points `into` lacks are appended.
void mergeCodeCoverage(CodeCoverage& into, const CodeCoverage& from);

// A block's points: lines and branches hit, toggle points whose bit changed (count > 0).
struct BlockCodeCoverage {
  std::string block;  // the RTL block (docs/rtl.md); "other" for a point outside every block
  std::size_t lines = 0, lines_hit = 0;
  std::size_t toggles = 0, toggles_hit = 0;
  std::vector<std::string> lines_missed;  // "delay_stream_reader.sv:42 (if)", in line order
  // "delay_stream.writer.offset_q[3..5,9]": the bits of each signal that never changed
  std::vector<std::string> toggles_missed;
};
// Per block, in block-name order.
std::vector<BlockCodeCoverage> summarizeCodeCoverage(const CodeCoverage& points);

// "RTL code coverage: delay_stream lines 210 of 214 (98%), toggles 900 of 1000 (90%); ...".
std::string codeCoverageSummaryLine(const std::vector<BlockCodeCoverage>& blocks);
// Each block's counts, then its lines not hit and its bits not toggled.
std::string formatCodeCoverageTable(const std::vector<BlockCodeCoverage>& blocks);

}  // namespace hsvsim::report
