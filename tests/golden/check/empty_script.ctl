// A script with nothing in it but this comment: a warning.
