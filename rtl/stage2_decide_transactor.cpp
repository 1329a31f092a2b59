#include "rtl/stage2_decide_transactor.h"

#include "Vstage2_decide.h"
#include "Vstage2_decide__coverage.h"
#include "Vstage2_decide__mutants.h"
#include "rtl/pin_coverage.h"
#include "rtl/verilator_messages.h"

namespace hsvsim::rtl {

Stage2DecideTransactor::Stage2DecideTransactor(const sc_core::sc_module_name& name,
                                               const config::PipelineConfig& config,
                                               mem::ArmedFault mutation, bool code_coverage)
    : sc_core::sc_module(name),
      clock_("clk", config.pipeline.clock_mhz),
      rst_n_("rst_n"),
      one_bit_("cfg_one_bit"),
      pair_valid_("pair_valid"),
      pair_ready_("pair_ready"),
      first_("pair_first"),
      boundary_("pair_boundary"),
      full_shadow_in_("pair_full_shadow"),
      psv_stencil_("pair_psv_stencil"),
      smin_in_("pair_smin"),
      relation_("pair_relation"),
      classified_("pair_classified"),
      forced_("pair_forced"),
      zfail_("pair_zfail"),
      fault_fs_("pair_fault_fs"),
      fault_skip_("pair_fault_skip"),
      decision_valid_("decision_valid"),
      decision_ready_("decision_ready"),
      clear_first_("decision_clear_first"),
      full_shadow_out_("decision_full_shadow"),
      fs_set_at_first_("decision_fs_set_at_first"),
      uniform_("decision_uniform"),
      force_("decision_force"),
      per_pixel_("decision_per_pixel"),
      counted_("decision_counted"),
      path_("decision_path"),
      uniform_value_("decision_uniform_value"),
      range_valid_("range_valid"),
      range_ready_("range_ready"),
      minmax_valid_("minmax_valid"),
      minmax_ready_("minmax_ready"),
      range_lo_("range_lo"),
      range_hi_("range_hi"),
      smin_out_("minmax_smin"),
      smax_out_("minmax_smax"),
      block_(mutation, code_coverage, "stage2_decide") {
  block_.make<Vstage2_decide, Vstage2_decide__coverage, Vstage2_decide__mutants>(
      [this](auto block) { return bindBlock(std::move(block)); });
  one_bit_.write(config.stage2.smin_smax_bits == 1);
  // The transactor takes every answer as it reads it.
  decision_ready_.write(true);
  minmax_ready_.write(true);
}

Stage2DecideTransactor::~Stage2DecideTransactor() = default;

template <class Block>
std::unique_ptr<sc_core::sc_module> Stage2DecideTransactor::bindBlock(
    std::unique_ptr<Block> block) {
  Block& b = *block;
  b.clk_i(clock_.signal);
  b.rst_ni(rst_n_);
  b.cfg_one_bit_i(one_bit_);
  b.pair_valid_i(pair_valid_);
  b.pair_ready_o(pair_ready_);
  b.pair_first_i(first_);
  b.pair_boundary_i(boundary_);
  b.pair_psv_stencil_i(psv_stencil_);
  b.pair_full_shadow_i(full_shadow_in_);
  b.pair_smin_i(smin_in_);
  b.pair_classified_i(classified_);
  b.pair_forced_i(forced_);
  b.pair_zfail_i(zfail_);
  b.pair_relation_i(relation_);
  b.pair_fault_fs_i(fault_fs_);
  b.pair_fault_skip_i(fault_skip_);
  b.decision_valid_o(decision_valid_);
  b.decision_ready_i(decision_ready_);
  b.decision_clear_first_o(clear_first_);
  b.decision_full_shadow_o(full_shadow_out_);
  b.decision_fs_set_at_first_o(fs_set_at_first_);
  b.decision_path_o(path_);
  b.decision_uniform_o(uniform_);
  b.decision_uniform_value_o(uniform_value_);
  b.decision_force_o(force_);
  b.decision_per_pixel_o(per_pixel_);
  b.decision_counted_o(counted_);
  b.range_valid_i(range_valid_);
  b.range_ready_o(range_ready_);
  b.range_lo_i(range_lo_);
  b.range_hi_i(range_hi_);
  b.minmax_valid_o(minmax_valid_);
  b.minmax_ready_i(minmax_ready_);
  b.minmax_smin_o(smin_out_);
  b.minmax_smax_o(smax_out_);
  return block;
}

void Stage2DecideTransactor::start() {
  if (reset_) return;
  reset_ = true;
  block_.startCoverage();
  rst_n_.write(false);
  for (int edge = 0; edge < 2; ++edge) cycle();
  rst_n_.write(true);
}

void Stage2DecideTransactor::cycle() {
  clock_.fall();
  clock_.waitForRise();
  clock_.rise();
  last_rise_ = sc_core::sc_time_stamp();
  // The block evaluates the edge in the next delta and its outputs change in the one after.
  wait(sc_core::SC_ZERO_TIME);
  wait(sc_core::SC_ZERO_TIME);
  checkAssertions(name(), last_rise_);
}

modules::TileDecision Stage2DecideTransactor::decide(const modules::TileDecisionInputs& in) {
  start();
  clock_.fall();
  pair_valid_.write(true);
  range_valid_.write(false);
  first_.write(in.first);
  boundary_.write(in.boundary);
  psv_stencil_.write(in.psv_stencil);
  full_shadow_in_.write(in.full_shadow);
  smin_in_.write(in.smin);
  classified_.write(in.classified);
  forced_.write(in.forced);
  zfail_.write(in.method == golden::StencilMethod::ZFail);
  relation_.write(static_cast<std::uint32_t>(in.relation));
  fault_fs_.write(in.fault_full_shadow);
  fault_skip_.write(in.fault_skip);
  cycle();
  if (!decision_valid_.read()) {
    SC_REPORT_ERROR(name(), "stage2_decide gave no decision a cycle after its pair");
  }
  modules::TileDecision d;
  d.clear_first = clear_first_.read();
  d.full_shadow = full_shadow_out_.read();
  d.fs_set_at_first = fs_set_at_first_.read();
  d.path = static_cast<modules::Stage2Path>(path_.read());
  d.uniform = uniform_.read();
  d.uniform_value = static_cast<std::uint8_t>(uniform_value_.read());
  d.force = force_.read();
  d.per_pixel = per_pixel_.read();
  d.counted = counted_.read();
  rtlPinCoverage().decision_path.sample(d.path, one_bit_.read() ? 1 : 0);
  return d;
}

modules::MinMax Stage2DecideTransactor::minMax(std::uint8_t lo, std::uint8_t hi) {
  start();
  clock_.fall();
  range_valid_.write(true);
  pair_valid_.write(false);
  range_lo_.write(lo);
  range_hi_.write(hi);
  cycle();
  if (!minmax_valid_.read()) {
    SC_REPORT_ERROR(name(), "stage2_decide gave no Smin / Smax a cycle after its range");
  }
  const modules::MinMax m{static_cast<std::uint8_t>(smin_out_.read()),
                          static_cast<std::uint8_t>(smax_out_.read())};
  rtlPinCoverage().decision_minmax.sample(m.smin == m.smax ? 0 : 1, one_bit_.read() ? 1 : 0);
  return m;
}

void Stage2DecideTransactor::traceSignals(sc_core::sc_trace_file* file,
                                          const std::string& scope) const {
  const std::string p = scope + ".";
  for (const sc_core::sc_signal<bool>* s :
       {&clock_.signal, &rst_n_, &pair_valid_, &pair_ready_, &first_, &boundary_, &full_shadow_in_,
        &classified_, &forced_, &decision_valid_, &clear_first_, &full_shadow_out_, &uniform_,
        &per_pixel_, &range_valid_, &minmax_valid_}) {
    sc_core::sc_trace(file, *s, p + s->basename());
  }
  for (const sc_core::sc_signal<std::uint32_t>* s :
       {&psv_stencil_, &smin_in_, &relation_, &path_, &uniform_value_, &smin_out_, &smax_out_}) {
    sc_core::sc_trace(file, *s, p + s->basename());
  }
}

}  // namespace hsvsim::rtl
