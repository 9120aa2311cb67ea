" Controller scene scripts (.ctl): docs/language.md. The statement words below are
" checked against the compiler's forms by editors/keywords_test.cpp: add a word there
" when a form takes a new one.
if exists('b:current_syntax')
  finish
endif

" Top-level statements: what a script declares.
syntax keyword ctlDeclaration import scene material model set light cast camera track path
syntax keyword ctlDeclaration wind gravity shots render collisions
" Every block's statement words (scene, material, model, primitive, set, light, cast,
" camera, track, path, render) and the grammar's own `display`.
syntax keyword ctlStatement number start end fps field width double_framing sudden_halt
syntax keyword ctlStatement color surface reflection mirror translucency atten_rate refraction texture
syntax keyword ctlStatement primitive display center rotation scale tube
syntax keyword ctlStatement ground plan lights background ambient fog
syntax keyword ctlStatement at intensity fade direction heading tilt angle
syntax keyword ctlStatement height pivot squash mass air_resistance cycle scheme cue cut pose stagger anticipate
syntax keyword ctlStatement lens zoom screen resolution cv
syntax keyword ctlStatement accelerate decelerate constant hold ease fair
syntax keyword ctlStatement renderer samples max_depth output

syntax match ctlComment "//.*$" contains=ctlTodo,@Spell
syntax keyword ctlTodo contained TODO FIXME XXX NOTE
syntax region ctlString start=+"+ skip=+\\.+ end=+"+ oneline
" A number, with its unit if it has one (30deg, 2.5s, 40%), a ratio (3:2), a range's '..'.
syntax match ctlNumber "\<\d\+\(\.\d\+\)\=\([eE][+-]\=\d\+\)\=\(\h\w*\)\=\>"
syntax match ctlNumber "\.\d\+\([eE][+-]\=\d\+\)\=\(\h\w*\)\=\>"
syntax match ctlOperator "->\|\.\.\|%\|="
syntax match ctlCsg "[+*]"

highlight default link ctlDeclaration Structure
highlight default link ctlStatement Keyword
highlight default link ctlComment Comment
highlight default link ctlTodo Todo
highlight default link ctlString String
highlight default link ctlNumber Number
highlight default link ctlOperator Operator
highlight default link ctlCsg Operator

let b:current_syntax = 'ctl'
