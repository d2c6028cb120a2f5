// SPDX-License-Identifier: AGPL-3.0-or-later
/// `vtmesh fuzz --update`: every sample is meshed as a design change of the model's defaults
/// (the paper §4–§5, through `vtmesh update`), checked, and diffed against the mesh it updated.
///
/// The campaign first meshes the defaults once, with the pinned -D values and --size if given:
///   vtmesh mesh MODEL [-D PIN]... [--size H] -o DIR/base/run          output: DIR/base/mesh.log
/// A failure there ends the campaign before any sample runs. Sample NNNN then runs in
/// DIR/samples/NNNN/:
///   a copy of DIR/base/run as run/
///   vtmesh update run MODEL -D ...                                     output: update.log
///   vtmesh check run/mesh.bdf --ref run/model.stl --json check.json    output: check.log
///   vtmesh diff run/previous/mesh.bdf run/mesh.bdf --json diff.json    output: diff.log
/// (a sample whose variant is the base's leaves the run as it was: see unchanged_report).
/// The update takes the place of `vtmesh mesh` in the outcomes (app/fuzz_campaign.h: exit 1
/// refused, 4 crashed, ...); the diff runs on a sample that checks valid, and a diff that
/// cannot run or read the decks makes the sample crashed. A sample that checks valid is still
/// invalid, with the reason, when update_problems finds anything:
///   - an element id reused (diff elements.reused_id > 0): the paper §5.3 keeps the ids of the
///     kept cells and numbers the new elements above the old ones, so no id may change meaning;
///   - a kept cell (in report.json "cells" but not in update.remeshed_cells) whose property id
///     is not untouched in the diff (its old elements not all kept, or others joined it);
///   - report.json's elements_kept / removed / added not the diff's kept / removed / added.
/// A fallback meshes the variant afresh but numbers it above the old ids as well, and every cell
/// of it is re-meshed: the first and third apply to it, the second has no kept cell to test.
/// A sample that checks valid keeps report.json, check.json, diff.json and the logs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/fuzz_campaign.h"

namespace vtm::app {

/// DIR/base/run: the campaign's run of the defaults.
std::filesystem::path base_run_dir(const FuzzConfig& cfg);
/// argv of the base run: `mesh MODEL -D PIN... [--size H] -o DIR/base/run`.
std::vector<std::string> base_argv(const FuzzConfig& cfg, const std::vector<std::string>& pins);
/// argv of a sample's update and diff steps (the diff's old deck: run/previous/mesh.bdf, or
/// the base run's when the update left no previous/).
std::vector<std::string> update_argv(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines);
std::vector<std::string> diff_argv(const FuzzConfig& cfg, std::size_t index);
/// The shell command that reproduces a sample from the base run: it replaces the sample's
/// run/ by a fresh copy of DIR/base/run, then runs update, check and diff.
std::string update_sample_command(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines,
                                  const std::vector<std::string>& check);

/// Copies DIR/base/run to the sample's run/ (replacing any). Throws IoError if it cannot.
void copy_base_run(const FuzzConfig& cfg, std::size_t index);

/// An update whose variant is the stored one (the same CSG source, every cell kept) leaves the
/// run as it was: no previous/, no "update" in report.json. `unchanged_report` is that
/// report with the "update" object of such an update (every element kept, "unchanged": true);
/// its diff compares the base run's deck with the sample's (diff_argv).
nlohmann::ordered_json unchanged_report(nlohmann::ordered_json report);

/// The figures of report.json's "update" object; none if the report has none (or a malformed one).
std::optional<UpdateFigures> update_figures(const nlohmann::ordered_json& report);

/// What makes an updated sample invalid (see above), one sentence each; empty when nothing is
/// wrong. `report`: the run's report.json; `diff`: diff.json.
std::vector<std::string> update_problems(const nlohmann::ordered_json& report, const nlohmann::ordered_json& diff);

/// The median of `values` (the mean of the two middle ones for an even count); none if empty.
std::optional<double> median(std::vector<double> values);

/// fuzz.json's "update" summary of the samples with update figures: "updated", "local" (of
/// which "unchanged"),
/// "fell_back", "fallback_reasons" {reason: count} (by reason), "kept_share_median" (all
/// updated samples, a fallback's share being 0) and "kept_share_median_local".
nlohmann::ordered_json update_summary(const std::vector<SampleResult>& results);
/// The printed line: "kept share median X %, N of M updated locally[, K fell back: ...]".
std::string update_summary_line(const nlohmann::ordered_json& summary);

}  // namespace vtm::app
