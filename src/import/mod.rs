pub mod matrix_component;
pub mod matrix_files;
