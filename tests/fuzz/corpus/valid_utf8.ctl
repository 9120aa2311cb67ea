title "Café — ünïcödé 😀 日本語"
label "tab\there" 1
