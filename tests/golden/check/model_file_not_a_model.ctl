// Issue 17: a model file that is not one (/etc/passwd) printed its lines in the errors.
// Its first word is no Appendix A keyword, so it is refused with none of its lines shown.
scene "t" { start 1; end 100 }
model robot from "/etc/passwd"
