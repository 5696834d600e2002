// SPDX-License-Identifier: GPL-3.0-or-later
// An open campaign: its store, its rig and its protocol (as stored in the
// campaign file), and whether a run over its matrix was interrupted.
#pragma once

#include <QString>
#include <filesystem>
#include <memory>

#include "data/campaign_store.hpp"
#include "rig/protocol.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::ui {

class Campaign {
 public:
  /// Creates a campaign file for a rig and a protocol (throws StoreError).
  static std::unique_ptr<Campaign> create(const std::filesystem::path& path, const rig::RigConfig& rig,
                                          const rig::Protocol& protocol);
  /// Opens a campaign file (throws StoreError, RigFileError, ProtocolError).
  static std::unique_ptr<Campaign> open(const std::filesystem::path& path);

  CampaignStore& store() { return store_; }
  const rig::RigConfig& rig() const { return rig_; }
  const rig::Protocol& protocol() const { return protocol_; }
  void setProtocol(const rig::Protocol& p);
  QString path() const { return QString::fromStdString(store_.path().string()); }
  QString title() const;
  /// A run was started and left before the end of its matrix.
  bool interrupted() const;
  /// First matrix condition still to run (matrix size when none).
  int resumeIndex() const;

 private:
  Campaign(CampaignStore s, rig::RigConfig r, rig::Protocol p);
  CampaignStore store_;
  rig::RigConfig rig_;
  rig::Protocol protocol_;
};

}  // namespace hydrocast::ui
