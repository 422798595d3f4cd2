#!/bin/sh
# argos3: ARGoS3's command line (argos3 -c FILE [-z] ...), run by swarmanoid.
exec "$(dirname "$0")/swarmanoid" argos3 "$@"
