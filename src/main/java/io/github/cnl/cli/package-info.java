/**
 * The {@code cnl} command line (picocli): {@link io.github.cnl.cli.CnlCommand} and one class per
 * subcommand ({@code run}, {@code sweep}, {@code merge}, {@code figures}, {@code reproduce},
 * {@code compare}, {@code demo}, {@code learn}, {@code predict}, {@code score}, {@code babble}).
 * The commands only parse and check options, then call the engine
 * ({@link io.github.cnl.experiment}), the studies ({@link io.github.cnl.studies}) and the figures
 * ({@link io.github.cnl.figures}); every option is checked before any episode runs or any file
 * is written, and a bad one exits with code 2 and one line that names it.
 *
 * <p><b>Not part of the stable API</b>, but for {@link io.github.cnl.cli.CnlCommand}, the only public
 * type meant for use (its {@code main},
 * and {@code commandLine()} for running the commands in process); the others may change in any
 * release. The commands, options, files and CSV columns are the stable interface.
 */
package io.github.cnl.cli;
