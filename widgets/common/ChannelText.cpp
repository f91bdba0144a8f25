// SPDX-License-Identifier: Apache-2.0
#include "common/ChannelText.h"

#include "method/Channel.h"

#include <algorithm>

namespace snapid::widgets {

namespace {
QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }
} // namespace

QString channelLabelText(int channel) { return text(channelInfo(std::clamp(channel, 0, kChannelCount - 1)).label); }

QString channelUnitText(int channel) { return text(channelInfo(std::clamp(channel, 0, kChannelCount - 1)).unit); }

} // namespace snapid::widgets
