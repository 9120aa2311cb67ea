-- Headless Neovim 0.7 drives `ctl lsp` as an animator's editor would (run.sh starts it):
-- open a script, make a typo, read the published diagnostic, undo it, hover, go to a
-- definition, format. Each result is one `key=value` line in $CTL_RESULT for run.sh to check.
local ctl, script, resultFile = os.getenv('CTL'), os.getenv('CTL_SCRIPT'), os.getenv('CTL_RESULT')
local results = {}
local function log(key, value) table.insert(results, key .. '=' .. tostring(value)) end

local function finish()
  local f = io.open(resultFile, 'w')
  f:write(table.concat(results, '\n') .. '\n')
  f:close()
  vim.cmd('qall!')
end

-- The first line holding `pattern` (0-based), and the 0-based column where it starts.
local function find(buf, pattern)
  for i, line in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
    local c = line:find(pattern, 1, true)
    if c then return i - 1, c - 1 end
  end
  error('no line holds ' .. pattern)
end

local function run()
  vim.cmd('edit ' .. script)
  local buf = vim.api.nvim_get_current_buf()
  local original = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
  local published = 0
  local id = vim.lsp.start_client({
    cmd = { ctl, 'lsp', '--debounce', '50' },
    name = 'ctl',
    root_dir = vim.fn.fnamemodify(script, ':h'),
    flags = { debounce_text_changes = 20 },
    handlers = {
      ['textDocument/publishDiagnostics'] = function(err, result, ctx, config)
        published = published + 1
        vim.lsp.diagnostic.on_publish_diagnostics(err, result, ctx, config)
      end,
    },
  })
  log('started', id ~= nil)
  vim.lsp.buf_attach_client(buf, id)
  local client = vim.lsp.get_client_by_id(id)
  log('opened', vim.wait(20000, function() return published >= 1 end, 20))
  log('clean', #vim.diagnostic.get(buf))

  -- The typo: `robot` -> `robt` in the cast statement.
  local line, col = find(buf, '= robot')
  local text = vim.api.nvim_buf_get_lines(buf, line, line + 1, false)[1]
  vim.api.nvim_buf_set_lines(buf, line, line + 1, false, { (text:gsub('= robot', '= robt', 1)) })
  log('diagnosed', vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 20))
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    local code = d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code)
    log('diagnostic', string.format('%d:%d:%s:%s', d.lnum, d.col, tostring(code), d.message))
  end
  vim.api.nvim_buf_set_lines(buf, line, line + 1, false, { text })
  log('fixed', vim.wait(20000, function() return #vim.diagnostic.get(buf) == 0 end, 20))

  local uri = vim.uri_from_bufnr(buf)
  local function request(method, l, c)
    local r = client.request_sync(method, { textDocument = { uri = uri },
                                            position = { line = l, character = c } }, 10000, buf)
    if not r or r.err then error(method .. ' failed: ' .. vim.inspect(r)) end
    return r.result
  end
  -- Hover on the track in `path … on aisle`, then on the path's first segment.
  local pl, pc = find(buf, 'on aisle')
  local hover = request('textDocument/hover', pl, pc + 3)
  log('hover_track', hover.contents.value:find('**track** `aisle`', 1, true) ~= nil)
  local sl, sc = find(buf, 'accelerate')
  hover = request('textDocument/hover', sl, sc)
  log('hover_segment', hover.contents.value:match('method: [%a ]+'))
  -- Definition of `robot`: into the stdlib.
  local def = request('textDocument/definition', line, col + 2)
  log('definition', vim.uri_to_fname(def.uri):match('stdlib/.*$') .. ':' .. def.range.start.line)

  -- Formatting: spaces and a blank line run out of place, put back by the server's edit.
  vim.api.nvim_buf_set_lines(buf, line, line + 1, false, { (text:gsub(' = ', '   =   ', 1)) })
  local il = find(buf, 'import "stdlib/cast/robot.ctl"')
  vim.api.nvim_buf_set_lines(buf, il + 1, il + 1, false, { '', '' })
  vim.lsp.buf.formatting_sync(nil, 10000)
  local now = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
  log('formatted', table.concat(now, '\n') == table.concat(original, '\n'))

  client.stop()
  log('stopped', vim.wait(10000, function() return client.is_stopped() end, 20))
end

local ok, err = pcall(run)
if not ok then log('error', err) end
finish()
