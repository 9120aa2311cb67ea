// Starts the Controller language server, `ctl lsp` over stdio, for .ctl scene scripts.
// It needs the vscode-languageclient package (`npm install` in this folder; it is not
// vendored here); highlighting works without it, from the TextMate grammar.
'use strict';
const vscode = require('vscode');

let client;

function activate(context) {
  let languageclient;
  try {
    languageclient = require('vscode-languageclient/node');
  } catch (e) {
    vscode.window.showWarningMessage(
      'Controller: run `npm install` in the extension folder for diagnostics and hover ' +
        '(vscode-languageclient is missing); highlighting works without it.');
    return;
  }
  const config = vscode.workspace.getConfiguration('controller.server');
  const command = config.get('path', 'ctl');
  const args = ['lsp', ...config.get('extraArgs', [])];
  const server = { command, args, transport: languageclient.TransportKind.stdio };
  client = new languageclient.LanguageClient(
    'controller', 'Controller (ctl lsp)', { run: server, debug: server },
    { documentSelector: [{ scheme: 'file', language: 'controller' }] });
  client.start();
  context.subscriptions.push({ dispose: () => client && client.stop() });
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
