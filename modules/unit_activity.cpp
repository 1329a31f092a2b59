#include "modules/unit_activity.h"

#include <algorithm>

namespace hsvsim::modules {
namespace {

std::vector<UnitActivity*>& registry() {
  static std::vector<UnitActivity*> r;
  return r;
}

}  // namespace

UnitActivity::UnitActivity(std::string unit) : unit_(std::move(unit)) {
  registry().push_back(this);
}

UnitActivity::~UnitActivity() {
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), this), r.end());
}

const std::vector<UnitActivity*>& UnitActivity::all() {
  return registry();
}

void UnitActivity::block(UnitState state, const std::string& reason) {
  state_ = state;
  state_code_ = static_cast<unsigned char>(state);
  reason_ = reason;
  blocked_since_ = sc_core::sc_time_stamp();
}

void UnitActivity::resume() {
  const sc_core::sc_time waited = sc_core::sc_time_stamp() - blocked_since_;
  (state_ == UnitState::Stalled ? stalled_ : idle_) += waited;
  state_ = UnitState::Busy;
  state_code_ = static_cast<unsigned char>(UnitState::Busy);
  reason_.clear();
  ++progress_;
}

void UnitActivity::addWaiting(UnitState state, const sc_core::sc_time& time) {
  (state == UnitState::Stalled ? stalled_ : idle_) += time;
  ++progress_;
}

void UnitActivity::addBusy(const sc_core::sc_time& compute, const sc_core::sc_time& memory) {
  compute_ += compute;
  memory_ += memory;
  ++progress_;
}

std::string blockedUnitsReport() {
  std::string report;
  for (const UnitActivity* a : UnitActivity::all()) {
    if (!a->blocked()) continue;
    if (!report.empty()) report += "; ";
    report += a->unit() + (a->state() == UnitState::Stalled ? ": stalled on " : ": idle on ") +
              a->blockedOn();
  }
  return report;
}

}  // namespace hsvsim::modules
