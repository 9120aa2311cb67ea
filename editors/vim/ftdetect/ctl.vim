" Controller scene scripts (.ctl). The extension is shared with the Academy's Color
" Transformation Language (and Vim's own runtime calls *.ctl Visual Basic), so a .ctl file
" is Controller's only when its content says so: a Controller `import "….ctl"`, or a
" top-level statement that names what it declares (`scene "name"`, `cast NAME = …`,
" `material NAME {`, …). A colour transform's `import "ACESlib.Utilities";` names a
" module, not a .ctl file, and its C-like declarations (`float x = 1.0;`) never start
" with those words.
function! s:IsController() abort
  let l:n = min([line('$'), 200])
  for l:line in getline(1, l:n)
    if l:line =~# '^\s*import\s\+"[^"]*\.ctl"'
          \ || l:line =~# '^\s*scene\s\+"'
          \ || l:line =~# '^\s*\(cast\|material\|model\|set\|light\|camera\|track\)\s\+\h\w*\s*[={]'
          \ || l:line =~# '^\s*path\s\+\h\w*\s\+\(on\|follows\)\>'
          \ || l:line =~# '^\s*render\s*{'
      return 1
    endif
  endfor
  return 0
endfunction

" `set filetype`, not `setfiletype`: it overrides Vim's own `*.ctl` → vb.
autocmd BufNewFile,BufRead *.ctl if s:IsController() | set filetype=ctl | endif
