# gravity plugin
