package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.junit.jupiter.api.Test;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine;

/**
 * Every command's help and usage render cleanly: picocli warns on its tracer (standard error) when a
 * description is not a valid format string, e.g. an unescaped {@code %}, and the help then shows the
 * raw text.
 */
class CommandHelpTest {

    /** What rendering the help of a command line and of all its subcommands printed. */
    private record Rendered(String help, String warnings) {
    }

    /**
     * Renders {@code --help} (through {@code execute}) and the usage message of every command below
     * {@code root}, capturing what picocli's tracer prints on standard error meanwhile.
     */
    private static Rendered render(CommandLine root) {
        List<CommandLine> all = new ArrayList<>();
        collect(root, all);
        ByteArrayOutputStream traced = new ByteArrayOutputStream();
        PrintStream before = System.err;
        StringWriter help = new StringWriter();
        System.setErr(new PrintStream(traced, true, StandardCharsets.UTF_8));
        try {
            for (CommandLine command : all) {
                CommandLine fresh = root;
                List<String> path = path(command);
                for (String name : path) {
                    fresh = fresh.getSubcommands().get(name);
                }
                fresh.usage(new PrintWriter(help, true));
                help.append(fresh.getUsageMessage());
                List<String> args = new ArrayList<>(path);
                args.add("--help");
                root.setOut(new PrintWriter(help, true));
                root.setErr(new PrintWriter(help, true));
                assertEquals(0, root.execute(args.toArray(String[]::new)), String.join(" ", args));
            }
        } finally {
            System.setErr(before);
        }
        return new Rendered(help.toString(), traced.toString(StandardCharsets.UTF_8));
    }

    private static void collect(CommandLine command, List<CommandLine> into) {
        into.add(command);
        for (CommandLine sub : command.getSubcommands().values()) {
            collect(sub, into);
        }
    }

    /** The subcommand names from the root to {@code command}. */
    private static List<String> path(CommandLine command) {
        List<String> names = new ArrayList<>();
        for (CommandLine c = command; c.getParent() != null; c = c.getParent()) {
            names.add(0, c.getCommandName());
        }
        return names;
    }

    @Test
    void everyCommandsHelpAndUsage_renderWithoutAPicocliWarning() {
        Rendered rendered = render(CnlCommand.commandLine());
        assertEquals("", rendered.warnings());
        assertFalse(rendered.help().contains("[picocli"), rendered.help());
        for (String sub : CnlCommand.commandLine().getSubcommands().keySet()) {
            assertTrue(rendered.help().contains("Usage: cnl " + sub), sub);
        }
    }

    @Command(name = "bad", mixinStandardHelpOptions = true)
    static final class UnescapedPercent implements Callable<Integer> {
        @Option(names = "--share", description = "A share (default: 2% of the span).")
        double share;

        @Override
        public Integer call() {
            return 0;
        }
    }

    @Test
    void anUnescapedPercentInADescription_isCaughtAsAWarning() {
        Rendered rendered = render(new CommandLine(new UnescapedPercent()));
        assertTrue(rendered.warnings().contains("[picocli WARN]"), rendered.warnings());
    }
}
