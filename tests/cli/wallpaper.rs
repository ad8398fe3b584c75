//! Command-line tests: wallpaper.
