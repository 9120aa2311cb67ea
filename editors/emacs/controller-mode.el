;;; controller-mode.el --- Major mode for Controller scene scripts (.ctl)  -*- lexical-binding: t; -*-

;; Highlighting, `//' comments and brace indentation for Controller's .ctl scene
;; scripts (docs/language.md).  The word lists are checked against the compiler's forms
;; by editors/keywords_test.cpp.  The .ctl extension is shared with the Academy's Color
;; Transformation Language, so a .ctl file opens in this mode only when its content is
;; Controller's (`controller-mode-script-p').  Diagnostics and hover come from `ctl lsp'
;; through eglot (docs/editors.md).

;;; Code:

(defgroup controller nil
  "Controller scene scripts."
  :group 'languages)

(defcustom controller-mode-indent-offset 2
  "Spaces per brace level (`ctl fmt' writes two)."
  :type 'integer
  :group 'controller)

(defconst controller-mode-declarations
  '("import" "scene" "material" "model" "set" "light" "cast" "camera" "track" "path"
    "wind" "gravity" "shots" "render" "collisions")
  "Top-level statement words.")

(defconst controller-mode-statements
  '("number" "start" "end" "fps" "field" "width" "double_framing" "sudden_halt"
    "color" "surface" "reflection" "mirror" "translucency" "atten_rate" "refraction" "texture"
    "primitive" "display" "center" "rotation" "scale" "tube"
    "ground" "plan" "lights" "background" "ambient" "fog"
    "at" "intensity" "fade" "direction" "heading" "tilt" "angle"
    "height" "pivot" "squash" "mass" "air_resistance" "cycle" "scheme" "cue" "cut" "pose"
    "stagger" "anticipate" "lens" "zoom" "screen" "resolution" "cv"
    "accelerate" "decelerate" "constant" "hold" "ease" "fair"
    "renderer" "samples" "max_depth" "output")
  "Statement words of every block, and the grammar's `display'.")

(defconst controller-mode-font-lock-keywords
  `((,(regexp-opt controller-mode-declarations 'symbols) . font-lock-keyword-face)
    (,(regexp-opt controller-mode-statements 'symbols) . font-lock-builtin-face)
    ("\\_<-?[0-9]*\\.?[0-9]+\\(?:[eE][-+]?[0-9]+\\)?\\(?:[A-Za-z_][A-Za-z_0-9]*\\|%\\)?"
     . font-lock-constant-face)
    ("->\\|\\.\\." . font-lock-preprocessor-face)))

(defvar controller-mode-syntax-table
  (let ((table (make-syntax-table)))
    (modify-syntax-entry ?/ ". 12" table)
    (modify-syntax-entry ?\n ">" table)
    (modify-syntax-entry ?\" "\"" table)
    (modify-syntax-entry ?_ "_" table)
    (modify-syntax-entry ?{ "(}" table)
    (modify-syntax-entry ?} "){" table)
    table)
  "Syntax table for `controller-mode': `//' comments to the end of the line.")

(defun controller-mode-indent-line ()
  "Indent the current line one level per enclosing brace."
  (interactive)
  (let* ((depth (save-excursion (car (syntax-ppss (line-beginning-position)))))
         (closing (save-excursion (back-to-indentation) (looking-at-p "}")))
         (column (* controller-mode-indent-offset (max 0 (if closing (1- depth) depth)))))
    (if (<= (current-column) (current-indentation))
        (indent-line-to column)
      (save-excursion (indent-line-to column)))))

;;;###autoload
(define-derived-mode controller-mode prog-mode "Controller"
  "Major mode for Controller scene scripts."
  :syntax-table controller-mode-syntax-table
  (setq-local font-lock-defaults '(controller-mode-font-lock-keywords))
  (setq-local comment-start "// ")
  (setq-local comment-end "")
  (setq-local comment-start-skip "//+\\s-*")
  (setq-local indent-line-function #'controller-mode-indent-line)
  (setq-local indent-tabs-mode nil))

;;;###autoload
(defun controller-mode-script-p ()
  "Whether the buffer is a Controller script, not a colour transform.
A Controller `import \"….ctl\"', or a top-level statement naming what it declares."
  (save-excursion
    (goto-char (point-min))
    (re-search-forward
     (concat "^[ \t]*\\(?:import[ \t]+\"[^\"\n]*\\.ctl\""
             "\\|scene[ \t]+\""
             "\\|\\(?:cast\\|material\\|model\\|set\\|light\\|camera\\|track\\)"
             "[ \t]+[A-Za-z_][A-Za-z_0-9]*[ \t]*[={]"
             "\\|path[ \t]+[A-Za-z_][A-Za-z_0-9]*[ \t]+\\(?:on\\|follows\\)\\_>"
             "\\|render[ \t]*{\\)")
     (min (point-max) 20000) t)))

;;;###autoload
(add-to-list 'magic-mode-alist
             (cons (lambda ()
                     (and buffer-file-name
                          (string-match-p "\\.ctl\\'" buffer-file-name)
                          (controller-mode-script-p)))
                   #'controller-mode))

(provide 'controller-mode)
;;; controller-mode.el ends here
