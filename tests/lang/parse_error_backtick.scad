// Another stray character.
echo(`a`);
