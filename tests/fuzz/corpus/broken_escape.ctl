title "bad \q escape"
name "ok" "and \é"
