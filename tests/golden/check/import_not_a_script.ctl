// Issue 17: an import of a file that is not a script printed its lines in the parse
// errors. Only .ctl files are imported; the file is not read.
import "/etc/passwd"
scene "t" { start 1; end 100 }
