//! The integration tests, compiled as one test binary (each binary links the whole crate, so one
//! binary instead of one per file saves most of a fresh `cargo test`'s linking time). Each module
//! is one behaviour; `common` holds the helpers they share (the shipped designs read from
//! `designs/`, the boomsim binary, tolerances).

#[path = "../common/mod.rs"]
mod common;

mod aero_loads;
mod any_command;
mod any_input;
mod any_plan_command;
mod bad_input;
mod batch;
mod bounded;
mod cli;
mod compare_cli;
mod design_new;
mod design_search;
mod events;
mod figures;
mod figures_print;
mod files_and_pipes;
mod flight;
mod golden;
mod hostile;
mod inflow;
mod install;
mod interrupt;
mod layout;
mod left_hand;
mod maker_mass;
mod map_cli;
mod mass_properties;
mod names;
mod out_format;
mod out_paths;
mod params;
mod plan_and_work;
mod plan_form;
mod plan_sheet;
mod readme_commands;
mod render_cli;
mod reproducible;
mod returns;
mod rigid;
mod rigid_adaptive;
mod scatter_chunks;
mod small_things;
mod solid;
mod solve;
mod solve_search;
mod tui_e2e;
mod tui_e2e_second_pass;
mod tui_screen;
mod user_names;
