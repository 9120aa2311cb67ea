// Helper for import_cycle_a: imports it back.
import "../import_cycle_a.ctl"
