package org.netconsole.link;

/**
 * An input the user named cannot be used (a file that is missing, foreign or the wrong one of a pair);
 * the message is the whole story, one line. Domain code throws it; each CLI shows it as its one-line
 * error with the bad-input exit status (link.cli.Cli), the GUIs show the message.
 */
public class BadInputException extends RuntimeException {
    public BadInputException(String message) {
        super(message);
    }
}
