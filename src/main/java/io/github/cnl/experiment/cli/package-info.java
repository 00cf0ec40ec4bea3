/**
 * The {@code cnl} command line (picocli): {@link io.github.cnl.experiment.cli.CnlCommand} and one class
 * per subcommand ({@code run}, {@code sweep}, {@code merge}, {@code figures}, {@code reproduce},
 * {@code compare}, {@code demo}). The commands only parse and check options, then call the experiment
 * package; every option is checked before any experience runs or any file is written.
 */
package io.github.cnl.experiment.cli;
