//! The integration tests as one test binary: each file of tests/ is a module here, its tests
//! named `file::test` (`cargo test --test suite invariants::` runs one file's). One binary is
//! one link and one build of the generic code they share, where 28 binaries took about half the
//! quick tier's build. A test stays a binary of its own (Cargo.toml, `[[test]]`) when it needs
//! the process to itself: a global allocator that counts (allocation, no_alloc), the working
//! directory (fuzz_abi), the process's threads, memory or mappings (live, mcap_threads,
//! memory_cycles, unload_cycles), or a binary of its own for valgrind (valgrind_lifecycle).
//!
//! A test that runs one of its own in a child process names it with [`common::test_path`].

mod common;
mod mcap_support;

mod abi;
mod changelog;
mod contact;
mod control_law;
mod crane_top;
mod docs_index;
mod feasible;
mod fixtures;
mod fmu_log;
mod generated_docs;
mod governor;
mod invariants;
mod kinematics;
mod mcap_child;
mod mcap_roundtrip;
mod model_vs_plant;
mod paper_scenario;
mod reach_task;
mod reliability;
mod sea;
mod setdown;
mod ship_to_ship;
mod solver;
mod state_across_processes;
mod state_blobs;
mod statics;
mod table_roundtrip;
mod task_scenario;
mod validation;
mod value_references;
mod vessel;
mod winch_fmu;
mod winches;
