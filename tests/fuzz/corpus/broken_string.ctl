label "unterminated
b 1
