package io.github.cnl.cli;

import io.github.cnl.figures.FigureWriter;
import io.github.cnl.figures.PaperFigures;
import io.github.cnl.studies.AnswerMethods;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.IExecutionExceptionHandler;
import picocli.CommandLine.IParameterExceptionHandler;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

/**
 * The {@code cnl} command line ({@code java -jar target/cnl-cli.jar}): one entry point whose
 * subcommands are listed in {@link #subcommands(Optional, AnswerMethods)}.
 *
 * <p>Exit codes: 0 done; 2 bad usage (unknown option, value out of range, malformed list, output not
 * writable), with one line on standard error and nothing written; 1 failure while running (an
 * episode failed, a file could not be written), with one line on standard error.
 */
@Command(name = "cnl", mixinStandardHelpOptions = true, versionProvider = BuildVersion.class,
        description = "Cooperative Neighborhood Learning: the arm experiments.")
public final class CnlCommand implements Callable<Integer> {

    /** Exit code of a usage error. */
    public static final int USAGE = 2;

    /** Exit code of a failure while running. */
    public static final int FAILURE = 1;

    @Spec
    CommandSpec spec;

    /** The root command; {@link #commandLine()} adds its subcommands. */
    public CnlCommand() {
    }

    /**
     * Runs the command line and exits with its code.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        if (System.getProperty(LOG_FORMAT) == null) {
            // the library's notes (System.Logger, to java.util.logging by default) on one line each
            System.setProperty(LOG_FORMAT, "%4$s: %5$s%6$s%n");
        }
        System.exit(commandLine().execute(args));
    }

    private static final String LOG_FORMAT = "java.util.logging.SimpleFormatter.format";

    /** {@return the command line with the built-in methods and exploitations and the figures, when available} */
    public static CommandLine commandLine() {
        return commandLine(figures());
    }

    /** @return the paper's figures ({@link PaperFigures#writeAll(java.nio.file.Path, java.nio.file.Path)}) */
    static Optional<FigureWriter> figures() {
        return Optional.of(PaperFigures::writeAll);
    }

    /**
     * The subcommands, in the order {@code cnl --help} lists them.
     *
     * @param figures draws the figures, if available
     * @param methods the methods {@code compare} reads and the exploitations {@code --exploitation} reads
     * @return one instance of each subcommand
     */
    static List<Object> subcommands(Optional<FigureWriter> figures, AnswerMethods methods) {
        List<Object> commands = new ArrayList<>();
        commands.add(new RunCommand(methods));
        commands.add(new SweepCommand(methods));
        commands.add(new MergeCommand(methods));
        figures.ifPresent(f -> commands.add(new FiguresCommand(f)));
        commands.add(new ReproduceCommand(methods, figures));
        commands.add(new CompareCommand(methods));
        commands.add(new LearnCommand());
        commands.add(new PredictCommand());
        commands.add(new ReachCommand());
        commands.add(new ScoreCommand());
        commands.add(new BabbleCommand());
        commands.add(new DemoCommand(methods, figures));
        return commands;
    }

    /**
     * The command line with the built-in methods and exploitations.
     *
     * @param figures draws the figures, if available
     * @return the configured command line
     */
    static CommandLine commandLine(Optional<FigureWriter> figures) {
        return commandLine(figures, AnswerMethods.builtIn());
    }

    /**
     * The command line with a registry of answer methods and exploitations: how methods other than the
     * built-in ones are compared and swept, and how tests run tiny configurations.
     *
     * @param figures draws the figures, if available
     * @param methods the methods {@code compare --methods} reads and the exploitations {@code --exploitation} reads
     * @return the configured command line
     */
    static CommandLine commandLine(Optional<FigureWriter> figures, AnswerMethods methods) {
        Objects.requireNonNull(methods, "methods");
        CommandLine cl = new CommandLine(new CnlCommand());
        for (Object sub : subcommands(figures, methods)) {
            CommandLine.Model.CommandSpec spec = CommandLine.Model.CommandSpec.forAnnotatedObject(sub);
            if (sub instanceof AxisOptions.Command command) {
                AxisOptions.add(spec, command);
            }
            if (sub instanceof DemoCommand demo) {
                demo.describeExploitations(spec);
            }
            cl.addSubcommand(new CommandLine(spec));
        }
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setParameterExceptionHandler(usageHandler());
        cl.setExecutionExceptionHandler(failureHandler());
        return cl;
    }

    private static IParameterExceptionHandler usageHandler() {
        return (ex, args) -> {
            CommandLine cl = ex.getCommandLine();
            String name = cl.getCommandSpec().qualifiedName();
            cl.getErr().println(name + ": " + Cli.firstLine(ex.getMessage()) + " (see '" + name + " --help')");
            cl.getErr().flush();
            return USAGE;
        };
    }

    private static IExecutionExceptionHandler failureHandler() {
        return (ex, cl, parseResult) -> {
            String message = ex.getMessage() == null ? ex.toString() : ex.getMessage();
            cl.getErr().println(cl.getCommandSpec().qualifiedName() + ": " + Cli.firstLine(message));
            cl.getErr().flush();
            return FAILURE;
        };
    }

    /** Without a subcommand: the usage, on standard error, and exit code 2. */
    @Override
    public Integer call() {
        spec.commandLine().usage(spec.commandLine().getErr());
        return USAGE;
    }
}
