// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_stage_plan.h
 * @brief The stage plan of a frame: what each stage did and why, in order.
 *
 * Every stage of a frame adds one entry: its name ("projection", "lic", "shade", "balance",
 * "bricking", ...), its status (ran, skipped, failed, or a note such as the stripe's rows) and
 * a text saying what it did or why not. Tests assert on the entries (Find()); users read Text(),
 * one line "name: text" per entry.
 */
#ifndef psl_stage_plan_h
#define psl_stage_plan_h

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace psl {
enum class StageStatus
{
  Ran,
  Skipped,
  Failed,
  Note ///< information about the frame (the stripe's rows, the balancing mode, ...)
};

/// "ran", "skipped", "failed" or "note".
const char* ToString(StageStatus s);

struct StageEntry
{
  std::string Stage;
  StageStatus Status = StageStatus::Note;
  std::string Text; ///< what it did or why not (the line after "stage: ")
};

class StagePlan
{
public:
  StagePlan();
  StagePlan(const StagePlan&) = delete;
  StagePlan& operator=(const StagePlan&) = delete;

  void Clear();
  /**
   * Start an entry; the returned stream receives its text, up to the next Add(). With no text,
   * the status word ("ran", "skipped", ...) is the text.
   */
  std::ostream& Add(const std::string& stage, StageStatus status);
  /// Append every entry of `other` (a sub-plan).
  void Append(StagePlan& other);

  /// The entries, in order.
  const std::vector<StageEntry>& Entries();
  /// The last entry of a stage, or null.
  const StageEntry* Find(const std::string& stage);
  /// One line "stage: text" per entry.
  std::string Text();

private:
  void Flush();
  std::vector<StageEntry> List;
  std::ostringstream Pending;
  bool Open = false;
};
}

#endif
