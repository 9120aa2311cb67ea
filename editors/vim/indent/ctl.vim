" Controller scene scripts: one level per open brace (docs/language.md §11, canonical
" layout: two spaces a level, as `ctl fmt` writes).
if exists('b:did_indent')
  finish
endif
let b:did_indent = 1

setlocal indentexpr=CtlIndent(v:lnum)
setlocal indentkeys=0},!^F,o,O
setlocal autoindent
let b:undo_indent = 'setlocal indentexpr< indentkeys< autoindent<'

if exists('*CtlIndent')
  finish
endif

" A line's braces with its strings and `//` comment taken out: (opens, closes).
function! s:Braces(line) abort
  let l:code = substitute(a:line, '"\(\\.\|[^"\\]\)*"', '""', 'g')
  let l:code = substitute(l:code, '//.*$', '', '')
  let l:opens = len(substitute(l:code, '[^{]', '', 'g'))
  let l:closes = len(substitute(l:code, '[^}]', '', 'g'))
  return [l:opens, l:closes]
endfunction

function! CtlIndent(lnum) abort
  let l:prev = prevnonblank(a:lnum - 1)
  if l:prev == 0
    return 0
  endif
  let l:ind = indent(l:prev)
  let [l:opens, l:closes] = s:Braces(getline(l:prev))
  " A line that starts with '}' closed its level on itself: count only the other closes.
  if getline(l:prev) =~# '^\s*}'
    let l:closes -= 1
  endif
  let l:ind += shiftwidth() * (l:opens - l:closes)
  if getline(a:lnum) =~# '^\s*}'
    let l:ind -= shiftwidth()
  endif
  return max([l:ind, 0])
endfunction
