"""A cluster of separate hosts on one machine (network and mount namespaces) for the
campaign engine's no-shared-filesystem test (tests/test_cluster_netns.py) and its
by-hand command (scripts/cluster-netns.sh, ``python -m cluster`` from tests/)."""
