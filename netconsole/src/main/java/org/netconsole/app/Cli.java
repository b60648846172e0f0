package org.netconsole.app;

import picocli.CommandLine;

/** Common picocli set-up: bad input is one line on stderr and a non-zero exit, never a stack trace. */
public final class Cli {
    private Cli() {
    }

    /** Exit code for bad input (usage errors, unreadable or foreign files). */
    public static final int EXIT_BAD_INPUT = 2;

    public static CommandLine newCommandLine(Object command) {
        CommandLine cl = new CommandLine(command);
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            String msg = ex.getMessage() == null ? ex.getClass().getSimpleName() : ex.getMessage();
            commandLine.getErr().println(commandLine.getCommandName() + ": " + msg);
            return ex instanceof UserException ue ? ue.exitCode() : EXIT_BAD_INPUT;
        });
        cl.setParameterExceptionHandler((ex, args) -> {
            CommandLine c = ex.getCommandLine();
            c.getErr().println(c.getCommandName() + ": " + ex.getMessage());
            c.getErr().println("Try '" + c.getCommandSpec().qualifiedName() + " --help' for more information.");
            return EXIT_BAD_INPUT;
        });
        return cl;
    }

    /** An error the user caused; its message is the whole story, shown as one line. */
    public static class UserException extends RuntimeException {
        private final int exitCode;

        public UserException(String message) {
            this(message, EXIT_BAD_INPUT);
        }

        public UserException(String message, int exitCode) {
            super(message);
            this.exitCode = exitCode;
        }

        public int exitCode() {
            return exitCode;
        }
    }
}
