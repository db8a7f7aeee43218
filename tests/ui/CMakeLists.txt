# Explorer tests: panel declarations and session apply rules (GL-free, always built).
buoyscope_add_test_dir(test_ui ui buoyscope_session)
