#!/usr/bin/env bash
# Gradescope's set-up (https://gradescope-autograders.readthedocs.io/en/latest/specs/), run once as root when the autograder's
# image is built, on Gradescope's Ubuntu image (22.04 by default), with this zip unpacked in /autograder/source: installs
# the .NET 10 SDK and builds the framework and the graders, so that grading a submission only builds the student's files.
set -euo pipefail
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

export DEBIAN_FRONTEND=noninteractive DOTNET_CLI_TELEMETRY_OPTOUT=1 DOTNET_NOLOGO=1 DOTNET_SKIP_FIRST_TIME_EXPERIENCE=1
apt-get update
# curl and certificates for the download; ICU, which .NET needs for globalisation (libicu-dev pulls in the release's libicuNN).
apt-get install -y --no-install-recommends ca-certificates curl libicu-dev

# Microsoft's install script (https://learn.microsoft.com/dotnet/core/tools/dotnet-install-script): the newest SDK of the
# 10.0 channel, which global.json (10.0.100, rollForward latestFeature) accepts.
curl -fsSL https://dot.net/v1/dotnet-install.sh -o /tmp/dotnet-install.sh
bash /tmp/dotnet-install.sh --channel 10.0 --install-dir /usr/share/dotnet
ln -sf /usr/share/dotnet/dotnet /usr/local/bin/dotnet
export DOTNET_ROOT=/usr/share/dotnet
dotnet --info

# Restore the packages and build now, while the image is made: grading then builds only the student's six files.
dotnet build "$source_dir/Assignments/Grade/Grade.csproj" -c Release -nologo
